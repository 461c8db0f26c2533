#pragma once
// The fast path's disk integral of a grid density f:
//   P(s) = h^2 sum_c f_c w(x_c - s),  w = F(u),  u ~ r_e - |x_c - s|,
// where F is the CDF of U(h) + U(sqrt(2) h): a step blurred radially by the sum of two
// uniforms. Its Fourier transform vanishes on the grid's first two reciprocal shells
// (|k| = 2 pi / h and 2 pi sqrt(2) / h), so the lattice error of the sum drops from ~0.5%
// (a one-cell linear ramp) to ~1e-4. r_e^2 = r^2 - h^2/4 makes the weights' area pi r^2, and
// the blur itself (variance h^2/4) is cancelled to second order by storing f - (h^2/8) lap f.
// u comes from the squared distance through a monotone cubic (no square root or division per
// cell): with v = (r_e^2 - d^2) / (2 r_e) = u - u^2 / (2 r_e), u = v + v^2/(2 r_e) +
// v^3/(2 r_e^2) + O(v^4/r_e^3), within ~0.01 cell over the edge for r >= 5 cells.
// P is C1 in s and the gradient returned is exactly that of P.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "coverage/box.hpp"
#include "trackcover/sim/belief.hpp"

namespace trackcover::sim::coverage_detail {

// Blur variance of the edge profile, in cells^2.
inline constexpr double kEdgeBlurVariance = 0.25;

// Sum of a run of values with four accumulators (a single one is latency-bound).
template <typename T>
inline double SumRun(const T* v, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += static_cast<double>(v[i]);
    s1 += static_cast<double>(v[i + 1]);
    s2 += static_cast<double>(v[i + 2]);
    s3 += static_cast<double>(v[i + 3]);
  }
  for (; i < n; ++i) s0 += static_cast<double>(v[i]);
  return (s0 + s1) + (s2 + s3);
}

// floor and ceil for values well inside int range: baseline x86-64 has no SSE4.1 round, and
// std::floor's portable sequence was a fifth of the disk integral's time.
inline int FloorToInt(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}
inline int CeilToInt(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i ? 1 : 0);
}
// x clamped to one past [lo, hi] first: a disk far wider than the grid (a huge radius) or a
// centre far off it gives indices beyond int, whose conversion is undefined.
inline double IndexInRange(double x, int lo, int hi) {
  return std::clamp(x, lo - 1.0, hi + 1.0);
}

// The edge profile for one radius: F(u(v)) and its derivative in v, v linear in d^2.
struct EdgeProfile {
  double a = 0.0;    // (w1 + w2) / 2: F = 0 below -a, 1 above a
  double b = 0.0;    // (w2 - w1) / 2
  double re2 = 0.0;  // r_e^2
  double inv_2re = 0.0;
  double c1 = 0.0;  // u = v + c1 v^2 + c2 v^3
  double c2 = 0.0;
  double inv_norm = 0.0;  // 1 / (2 w1 w2)
  double outer2 = 0.0;    // F = 0 for d^2 >= outer2
  double inner2 = -1.0;   // F = 1 for d^2 <= inner2 (negative: no such cell)

  EdgeProfile(double r, double h) {
    const double w1 = h;
    const double w2 = std::sqrt(2.0) * h;
    a = 0.5 * (w1 + w2);
    b = 0.5 * (w2 - w1);
    inv_norm = 1.0 / (2.0 * w1 * w2);
    // Below a quarter cell the disk is not resolved anyway; keep the map finite.
    const double re =
        std::max(std::sqrt(std::max(r * r - kEdgeBlurVariance * h * h, 0.0)), 0.25 * h);
    re2 = re * re;
    inv_2re = 0.5 / re;
    c1 = inv_2re;
    c2 = 0.5 / re2;
    // The edge's ends in d^2: u(v) = -a and +a solved by Newton (u is increasing in v).
    outer2 = re2 - 2.0 * re * SolveV(-a);
    const double v_in = SolveV(a);
    inner2 = v_in < 0.5 * re ? re2 - 2.0 * re * v_in : -1.0;
  }
  double U(double v) const { return v + v * v * (c1 + c2 * v); }
  double DuDv(double v) const { return 1.0 + v * (2.0 * c1 + 3.0 * c2 * v); }
  double SolveV(double u) const {
    double v = u;
    for (int i = 0; i < 30; ++i) {
      const double step = (U(v) - u) / DuDv(v);
      v -= step;
      if (std::abs(step) < 1e-15 * (1.0 + std::abs(v))) break;
    }
    return v;
  }
};

// Accumulates the blurred edge over a batch of cells given by their offsets from the centre
// (dx, dy) and values f: sum f F(u) (without 1/(2 w1 w2)) and sum f F'(u) du/dv (dx, dy)
// (without 2/(2 w1 w2) and 1/r_e). Cells are independent, so on x86-64 they go two at a time.
struct EdgeSums {
  double edge = 0.0;
  double gx = 0.0;
  double gy = 0.0;
};
inline void AccumulateEdge(const double* dx, const double* dy, const double* f, int n,
                           const EdgeProfile& e, EdgeSums* sums) {
  int i = 0;
#if defined(__SSE2__)
  __m128d e_acc = _mm_setzero_pd();
  __m128d gx_acc = _mm_setzero_pd();
  __m128d gy_acc = _mm_setzero_pd();
  const __m128d va = _mm_set1_pd(e.a);
  const __m128d vb = _mm_set1_pd(e.b);
  const __m128d vre2 = _mm_set1_pd(e.re2);
  const __m128d vinv = _mm_set1_pd(e.inv_2re);
  const __m128d vc1 = _mm_set1_pd(e.c1);
  const __m128d vc2 = _mm_set1_pd(e.c2);
  const __m128d v2c1 = _mm_set1_pd(2.0 * e.c1);
  const __m128d v3c2 = _mm_set1_pd(3.0 * e.c2);
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d zero = _mm_setzero_pd();
  for (; i + 2 <= n; i += 2) {
    const __m128d x = _mm_loadu_pd(dx + i);
    const __m128d y = _mm_loadu_pd(dy + i);
    const __m128d fv = _mm_loadu_pd(f + i);
    const __m128d d2 = _mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y));
    const __m128d v = _mm_mul_pd(_mm_sub_pd(vre2, d2), vinv);
    const __m128d u =
        _mm_add_pd(v, _mm_mul_pd(_mm_mul_pd(v, v), _mm_add_pd(vc1, _mm_mul_pd(vc2, v))));
    const __m128d dudv = _mm_add_pd(one, _mm_mul_pd(v, _mm_add_pd(v2c1, _mm_mul_pd(v3c2, v))));
    const __m128d p1 = _mm_max_pd(_mm_add_pd(u, va), zero);
    const __m128d p2 = _mm_max_pd(_mm_add_pd(u, vb), zero);
    const __m128d p3 = _mm_max_pd(_mm_sub_pd(u, vb), zero);
    const __m128d p4 = _mm_max_pd(_mm_sub_pd(u, va), zero);
    const __m128d cdf = _mm_add_pd(
        _mm_sub_pd(_mm_sub_pd(_mm_mul_pd(p1, p1), _mm_mul_pd(p2, p2)), _mm_mul_pd(p3, p3)),
        _mm_mul_pd(p4, p4));
    const __m128d pdf = _mm_add_pd(_mm_sub_pd(_mm_sub_pd(p1, p2), p3), p4);
    const __m128d slope = _mm_mul_pd(_mm_mul_pd(fv, pdf), dudv);
    e_acc = _mm_add_pd(e_acc, _mm_mul_pd(fv, cdf));
    gx_acc = _mm_add_pd(gx_acc, _mm_mul_pd(slope, x));
    gy_acc = _mm_add_pd(gy_acc, _mm_mul_pd(slope, y));
  }
  alignas(16) double lanes[6];
  _mm_store_pd(lanes, e_acc);
  _mm_store_pd(lanes + 2, gx_acc);
  _mm_store_pd(lanes + 4, gy_acc);
  sums->edge += lanes[0] + lanes[1];
  sums->gx += lanes[2] + lanes[3];
  sums->gy += lanes[4] + lanes[5];
#endif
  for (; i < n; ++i) {
    const double v = (e.re2 - (dx[i] * dx[i] + dy[i] * dy[i])) * e.inv_2re;
    const double u = e.U(v);
    const double p1 = std::max(u + e.a, 0.0);
    const double p2 = std::max(u + e.b, 0.0);
    const double p3 = std::max(u - e.b, 0.0);
    const double p4 = std::max(u - e.a, 0.0);
    const double slope = f[i] * (p1 - p2 - p3 + p4) * e.DuDv(v);
    sums->edge += f[i] * (p1 * p1 - p2 * p2 - p3 * p3 + p4 * p4);
    sums->gx += slope * dx[i];
    sums->gy += slope * dy[i];
  }
}

// Asks for the cache lines SmoothDiskIntegral(f, g, s, r) will read. The stored marginals
// (tens of MB) do not fit in cache, so evaluating J is bound by memory latency unless the next
// time's disks are fetched while the current ones are summed.
template <typename T>
void PrefetchDisk(const Box<T>& f, const GridGeometry& g, const Eigen::Vector2d& s, double r) {
#if defined(__GNUC__)
  const double inv_h = 1.0 / g.cell;
  const double reach = (r + 1.3 * g.cell) * inv_h;
  const double us = (s.x() - g.x0) * inv_h;
  const double vs = (s.y() - g.y0) * inv_h;
  const int fx1 = f.ix0 + f.nx - 1;
  const int fy1 = f.iy0 + f.ny - 1;
  const int x0 = std::max(CeilToInt(IndexInRange(us - reach, f.ix0, fx1)), f.ix0);
  const int x1 = std::min(FloorToInt(IndexInRange(us + reach, f.ix0, fx1)), fx1);
  const int y0 = std::max(CeilToInt(IndexInRange(vs - reach, f.iy0, fy1)), f.iy0);
  const int y1 = std::min(FloorToInt(IndexInRange(vs + reach, f.iy0, fy1)), fy1);
  if (x0 > x1) return;
  for (int iy = y0; iy <= y1; ++iy) {
    const T* row = f.Row(iy);
    __builtin_prefetch(row + (x0 - f.ix0));
    __builtin_prefetch(row + (x1 - f.ix0));
  }
#else
  (void)f, (void)g, (void)s, (void)r;
#endif
}

// `e` is EdgeProfile(r, g.cell), built once per radius by callers that evaluate many disks.
template <typename T>
double SmoothDiskIntegral(const Box<T>& f, const GridGeometry& g, const Eigen::Vector2d& s,
                          const EdgeProfile& e, Eigen::Vector2d* grad) {
  const double h = g.cell;
  const double inv_h = 1.0 / h;
  const double us = (s.x() - g.x0) * inv_h;
  const double vs = (s.y() - g.y0) * inv_h;
  const double reach = std::sqrt(e.outer2) * inv_h;
  const int fx1 = f.ix0 + f.nx - 1;
  const int fy1 = f.iy0 + f.ny - 1;
  const int y0 = std::max(CeilToInt(IndexInRange(vs - reach, f.iy0, fy1)), f.iy0);
  const int y1 = std::min(FloorToInt(IndexInRange(vs + reach, f.iy0, fy1)), fy1);
  double core = 0.0;  // sum of f where w = 1
  EdgeSums sums;
  // Edge cells are batched so AccumulateEdge can pair them.
  constexpr int kBatch = 128;
  double bx[kBatch], by[kBatch], bf[kBatch];
  int nb = 0;
  auto push = [&](double dx, double dy, double fv) {
    bx[nb] = dx;
    by[nb] = dy;
    bf[nb] = fv;
    if (++nb == kBatch) {
      AccumulateEdge(bx, by, bf, nb, e, &sums);
      nb = 0;
    }
  };
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = (iy - vs) * h;
    const double dy2 = dy * dy;
    if (dy2 >= e.outer2) continue;
    const double half_out = std::sqrt(e.outer2 - dy2) * inv_h;
    const int xa = std::max(CeilToInt(IndexInRange(us - half_out, f.ix0, fx1)), f.ix0);
    const int xb = std::min(FloorToInt(IndexInRange(us + half_out, f.ix0, fx1)), fx1);
    if (xa > xb) continue;
    // Columns [ia, ib] lie strictly inside the inner circle: weight 1, no gradient.
    int ia = xb + 1;
    int ib = xb;
    if (dy2 < e.inner2) {
      const double half_in = std::sqrt(e.inner2 - dy2) * inv_h;
      ia = std::max(FloorToInt(IndexInRange(us - half_in, xa, xb)) + 1, xa);
      ib = std::min(CeilToInt(IndexInRange(us + half_in, xa, xb)) - 1, xb);
      if (ia > ib) {
        ia = xb + 1;
        ib = xb;
      }
    }
    const T* row = f.Row(iy);  // row[ix - f.ix0] is column ix
    const int left_end = std::min(ia, xb + 1);
    for (int ix = xa; ix < left_end; ++ix) {
      push((ix - us) * h, dy, static_cast<double>(row[ix - f.ix0]));
    }
    if (ib >= ia) core += SumRun(row + (ia - f.ix0), ib - ia + 1);
    for (int ix = std::max(ib + 1, left_end); ix <= xb; ++ix) {
      push((ix - us) * h, dy, static_cast<double>(row[ix - f.ix0]));
    }
  }
  AccumulateEdge(bx, by, bf, nb, e, &sums);
  const double area = h * h;
  // dw/ds = F'(u) du/dv dv/ds with dv/ds = (x_c - s) / r_e, F' = 2 (p1 - p2 - p3 + p4) inv_norm.
  const double gscale = 2.0 * area * e.inv_norm * (2.0 * e.inv_2re);
  if (grad) *grad = Eigen::Vector2d(gscale * sums.gx, gscale * sums.gy);
  return area * (core + e.inv_norm * sums.edge);
}

template <typename T>
double SmoothDiskIntegral(const Box<T>& f, const GridGeometry& g, const Eigen::Vector2d& s,
                          double r, Eigen::Vector2d* grad) {
  return SmoothDiskIntegral(f, g, s, EdgeProfile(r, g.cell), grad);
}

}  // namespace trackcover::sim::coverage_detail
