#pragma once
// A dense rectangle of grid values addressed by global node indices: beliefs, kernels and
// spline coefficients each live on the small box where they are non-zero, not on the grid.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace trackcover::sim::coverage_detail {

template <typename T>
struct Box {
  int ix0 = 0;  // global index of the first column
  int iy0 = 0;  // global index of the first row
  int nx = 0;
  int ny = 0;
  std::vector<T> v;  // row-major

  static Box Zeros(int x0, int y0, int w, int h) {
    Box b;
    b.Reset(x0, y0, w, h);
    return b;
  }
  // Resizes to [x0, x0 + w) x [y0, y0 + h), all zero, reusing the allocation: the fast path
  // builds hundreds of marginals and fresh allocations would cost page faults each time.
  void Reset(int x0, int y0, int w, int h) {
    ix0 = x0;
    iy0 = y0;
    nx = std::max(w, 0);
    ny = std::max(h, 0);
    v.assign(static_cast<std::size_t>(nx) * ny, T{0});
  }
  // As Reset, for a box every entry of which the caller overwrites: contents unspecified.
  void Reshape(int x0, int y0, int w, int h) {
    ix0 = x0;
    iy0 = y0;
    nx = std::max(w, 0);
    ny = std::max(h, 0);
    v.resize(static_cast<std::size_t>(nx) * ny);
  }
  bool Empty() const { return nx == 0 || ny == 0; }
  T* Row(int iy) { return v.data() + static_cast<std::size_t>(iy - iy0) * nx; }
  const T* Row(int iy) const { return v.data() + static_cast<std::size_t>(iy - iy0) * nx; }
  T At(int ix, int iy) const {
    if (ix < ix0 || iy < iy0 || ix >= ix0 + nx || iy >= iy0 + ny) return T{0};
    return Row(iy)[ix - ix0];
  }
  double Sum() const {
    double s = 0.0;
    for (const T& x : v) s += x;
    return s;
  }
};

template <typename To, typename From>
void CastInto(const Box<From>& b, Box<To>* out) {
  out->Reshape(b.ix0, b.iy0, b.nx, b.ny);
  std::copy(b.v.begin(), b.v.end(), out->v.begin());
}

template <typename To, typename From>
Box<To> CastBox(const Box<From>& b) {
  Box<To> out;
  CastInto(b, &out);
  return out;
}

// A rectangle of global indices [x0, x1) x [y0, y1).
struct Rect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

// *out = the sub-box [x0, x1) x [y0, y1) of b (converted to U), zero where b holds nothing.
template <typename U, typename T>
void SubBoxInto(const Box<T>& b, const Rect& r, Box<U>* out) {
  out->Reset(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  const int cx0 = std::max(r.x0, b.ix0);
  const int cx1 = std::min(r.x1, b.ix0 + b.nx);
  const int cy0 = std::max(r.y0, b.iy0);
  const int cy1 = std::min(r.y1, b.iy0 + b.ny);
  for (int iy = cy0; iy < cy1; ++iy) {
    std::copy(b.Row(iy) + (cx0 - b.ix0), b.Row(iy) + (cx1 - b.ix0), out->Row(iy) + (cx0 - r.x0));
  }
}

template <typename T>
Box<T> SubBox(const Box<T>& b, int x0, int y0, int x1, int y1) {
  Box<T> out;
  SubBoxInto(b, Rect{x0, y0, x1, y1}, &out);
  return out;
}

// Sets entries below `threshold` in magnitude to exactly zero: far tails of 1e-30 carry no
// mass but would make P_d a tiny non-zero far from the target instead of 0.
template <typename T>
void FlushNegligible(Box<T>* b, double threshold) {
  for (T& x : b->v) {
    if (!(static_cast<double>(x < T{0} ? -x : x) >= threshold)) x = T{0};
  }
}

// Largest magnitude in the box.
template <typename T>
double MaxAbs(const Box<T>& b) {
  double m = 0.0;
  for (const T& x : b.v) m = std::max(m, static_cast<double>(x < T{0} ? -x : x));
  return m;
}

template <typename T>
Rect Extent(const Box<T>& b) {
  return Rect{b.ix0, b.iy0, b.ix0 + b.nx, b.iy0 + b.ny};
}

// The part of b inside `limit`, less the border rows and columns whose absolute sum is
// negligible: dropped greedily from the four sides while the dropped absolute sum stays within
// `budget` (a quarter per side keeps the four passes independent).
template <typename T>
Rect TrimmedRect(const Box<T>& b, const Rect& limit, double budget) {
  const Rect r{std::max(b.ix0, limit.x0), std::max(b.iy0, limit.y0),
               std::min(b.ix0 + b.nx, limit.x1), std::min(b.iy0 + b.ny, limit.y1)};
  if (r.x1 <= r.x0 || r.y1 <= r.y0) return Rect{};
  std::vector<double> row_abs(r.y1 - r.y0, 0.0);
  std::vector<double> col_abs(r.x1 - r.x0, 0.0);
  for (int iy = r.y0; iy < r.y1; ++iy) {
    const T* row = b.Row(iy) + (r.x0 - b.ix0);
    double s = 0.0;
    for (int c = 0; c < r.x1 - r.x0; ++c) {
      const double a = row[c] < T{0} ? -static_cast<double>(row[c]) : static_cast<double>(row[c]);
      s += a;
      col_abs[c] += a;
    }
    row_abs[iy - r.y0] = s;
  }
  const double side = 0.25 * budget;
  int r0 = 0, r1 = static_cast<int>(row_abs.size()), c0 = 0, c1 = static_cast<int>(col_abs.size());
  for (double acc = 0.0; r0 < r1 && acc + row_abs[r0] <= side; ++r0) acc += row_abs[r0];
  for (double acc = 0.0; r1 > r0 && acc + row_abs[r1 - 1] <= side; --r1) acc += row_abs[r1 - 1];
  for (double acc = 0.0; c0 < c1 && acc + col_abs[c0] <= side; ++c0) acc += col_abs[c0];
  for (double acc = 0.0; c1 > c0 && acc + col_abs[c1 - 1] <= side; --c1) acc += col_abs[c1 - 1];
  if (r1 <= r0 || c1 <= c0) return Rect{};
  return Rect{r.x0 + c0, r.y0 + r0, r.x0 + c1, r.y0 + r1};
}

// In place: keeps only the part of b inside `limit` (e.g. the grid) and trims it as
// TrimmedRect does; returns the signed sum removed (what left `limit` and the borders).
template <typename T>
double CropAndTrim(Box<T>* b, const Rect& limit, double budget) {
  const Rect r = TrimmedRect(*b, limit, budget);
  const Rect e = Extent(*b);
  if (r.x0 == e.x0 && r.y0 == e.y0 && r.x1 == e.x1 && r.y1 == e.y1) return 0.0;
  const double before = b->Sum();
  Box<T> out;
  SubBoxInto(*b, r, &out);
  *b = std::move(out);
  return before - b->Sum();
}

}  // namespace trackcover::sim::coverage_detail
