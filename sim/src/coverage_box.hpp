#pragma once
// A dense rectangle of grid values addressed by global node indices: beliefs, kernels and
// spline coefficients each live on the small box where they are non-zero, not on the grid.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace trackcover::sim::coverage_detail {

template <typename T>
struct Box {
  int ix0 = 0;  // global index of the first column
  int iy0 = 0;  // global index of the first row
  int nx = 0;
  int ny = 0;
  std::vector<T> v;  // row-major

  static Box Zeros(int ix0, int iy0, int nx, int ny) {
    Box b;
    b.ix0 = ix0;
    b.iy0 = iy0;
    b.nx = std::max(nx, 0);
    b.ny = std::max(ny, 0);
    b.v.assign(static_cast<std::size_t>(b.nx) * b.ny, T{0});
    return b;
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

// The sub-box [x0, x1) x [y0, y1) (global indices) of b, zero where b holds nothing.
template <typename T>
Box<T> SubBox(const Box<T>& b, int x0, int y0, int x1, int y1) {
  Box<T> out = Box<T>::Zeros(x0, y0, x1 - x0, y1 - y0);
  const int cx0 = std::max(x0, b.ix0);
  const int cx1 = std::min(x1, b.ix0 + b.nx);
  const int cy0 = std::max(y0, b.iy0);
  const int cy1 = std::min(y1, b.iy0 + b.ny);
  for (int iy = cy0; iy < cy1; ++iy) {
    std::copy(b.Row(iy) + (cx0 - b.ix0), b.Row(iy) + (cx1 - b.ix0), out.Row(iy) + (cx0 - x0));
  }
  return out;
}

// Keeps the part of b inside [0, nx) x [0, ny); returns the sum of what was cut away.
template <typename T>
double CropToGrid(Box<T>* b, int grid_nx, int grid_ny) {
  const double before = b->Sum();
  const int x0 = std::max(b->ix0, 0);
  const int y0 = std::max(b->iy0, 0);
  const int x1 = std::min(b->ix0 + b->nx, grid_nx);
  const int y1 = std::min(b->iy0 + b->ny, grid_ny);
  if (x0 == b->ix0 && y0 == b->iy0 && x1 == b->ix0 + b->nx && y1 == b->iy0 + b->ny) return 0.0;
  *b = SubBox(*b, x0, y0, std::max(x1, x0), std::max(y1, y0));
  return before - b->Sum();
}

// Drops border rows and columns whose absolute sum is negligible, greedily from the four sides
// while the dropped absolute sum stays within `budget`; returns the signed sum dropped.
template <typename T>
double TrimBorders(Box<T>* b, double budget) {
  if (b->Empty()) return 0.0;
  std::vector<double> row_abs(b->ny, 0.0);
  std::vector<double> col_abs(b->nx, 0.0);
  for (int r = 0; r < b->ny; ++r) {
    const T* row = b->v.data() + static_cast<std::size_t>(r) * b->nx;
    for (int c = 0; c < b->nx; ++c) {
      const double a = row[c] < 0 ? -static_cast<double>(row[c]) : static_cast<double>(row[c]);
      row_abs[r] += a;
      col_abs[c] += a;
    }
  }
  // A quarter of the budget per side keeps the four greedy passes independent.
  const double side_budget = 0.25 * budget;
  int r0 = 0, r1 = b->ny, c0 = 0, c1 = b->nx;
  for (double acc = 0.0; r0 < r1 && acc + row_abs[r0] <= side_budget; ++r0) acc += row_abs[r0];
  for (double acc = 0.0; r1 > r0 && acc + row_abs[r1 - 1] <= side_budget; --r1) {
    acc += row_abs[r1 - 1];
  }
  for (double acc = 0.0; c0 < c1 && acc + col_abs[c0] <= side_budget; ++c0) acc += col_abs[c0];
  for (double acc = 0.0; c1 > c0 && acc + col_abs[c1 - 1] <= side_budget; --c1) {
    acc += col_abs[c1 - 1];
  }
  if (r0 == 0 && c0 == 0 && r1 == b->ny && c1 == b->nx) return 0.0;
  const double before = b->Sum();
  *b = SubBox(*b, b->ix0 + c0, b->iy0 + r0, b->ix0 + c1, b->iy0 + r1);
  return before - b->Sum();
}

}  // namespace trackcover::sim::coverage_detail
