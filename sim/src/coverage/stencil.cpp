#include "coverage/stencil.hpp"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "coverage/disk.hpp"

namespace trackcover::sim::coverage_detail {
namespace {

// Largest stencil reach tabulated (r up to ~10 cells); wider disks use the direct sum.
constexpr int kMaxReach = 13;

int ReachFor(double r, double cell) {
  const double edge = 0.5 * (1.0 + std::sqrt(2.0)) * cell;  // half-width of the blurred edge
  return static_cast<int>(std::ceil((r + edge) / cell)) + 1;
}

}  // namespace

bool DiskStencils::Worthwhile(double r, double cell) {
  // In doubles: ReachFor's int would overflow for a huge radius.
  const double edge = 0.5 * (1.0 + std::sqrt(2.0)) * cell;
  return r > 0.0 && std::ceil((r + edge) / cell) + 1.0 <= kMaxReach;
}

DiskStencils::DiskStencils(double r, double cell)
    : radius_(r), reach_(ReachFor(r, cell)), width_(2 * reach_ + 1) {
  // F(u): CDF of U(w1) + U(w2), w1 = h, w2 = sqrt(2) h; u = r_e - d with the true distance.
  const double w1 = cell;
  const double w2 = std::sqrt(2.0) * cell;
  const double a = 0.5 * (w1 + w2);
  const double b = 0.5 * (w2 - w1);
  const double norm = 1.0 / (2.0 * w1 * w2);
  const double re = std::sqrt(std::max(r * r - kEdgeBlurVariance * cell * cell, 0.0));
  auto edge = [&](double d) {
    const double u = re - d;
    if (u >= a) return 1.0;
    const double p1 = std::max(u + a, 0.0);
    const double p2 = std::max(u + b, 0.0);
    const double p3 = std::max(u - b, 0.0);
    const double p4 = std::max(u - a, 0.0);
    return norm * (p1 * p1 - p2 * p2 - p3 * p3 + p4 * p4);
  };
  weights_.assign(TableOffset(0, kStencilSub + 1), 0.0f);
  first_.assign(width_, width_);
  last_.assign(width_, -1);
  for (int j = 0; j <= kStencilSub; ++j) {
    for (int i = 0; i <= kStencilSub; ++i) {
      float* t = weights_.data() + TableOffset(i, j);
      const double fu = static_cast<double>(i) / kStencilSub;
      const double fv = static_cast<double>(j) / kStencilSub;
      for (int row = 0; row < width_; ++row) {
        for (int col = 0; col < width_; ++col) {
          const double dx = (col - reach_ - fu) * cell;
          const double dy = (row - reach_ - fv) * cell;
          const float w = static_cast<float>(edge(std::sqrt(dx * dx + dy * dy)));
          t[row * width_ + col] = w;
          if (w != 0.0f) {
            first_[row] = std::min(first_[row], col);
            last_[row] = std::max(last_[row], col);
          }
        }
      }
    }
  }
}

double DiskStencils::Integral(const Box<float>& f, const GridGeometry& g, const Eigen::Vector2d& s,
                              Eigen::Vector2d* grad) const {
  const double inv_h = 1.0 / g.cell;
  const double us = (s.x() - g.x0) * inv_h;
  const double vs = (s.y() - g.y0) * inv_h;
  // Beyond the stencils' reach of f's box every term is 0 (and far beyond, the ints overflow).
  if (!(us > f.ix0 - reach_ - 2.0 && us < f.ix0 + f.nx + reach_ + 1.0 &&
        vs > f.iy0 - reach_ - 2.0 && vs < f.iy0 + f.ny + reach_ + 1.0)) {
    if (grad) grad->setZero();
    return 0.0;
  }
  const int cx = FloorToInt(us);
  const int cy = FloorToInt(vs);
  // Offset within the cell on the table lattice, and the bilinear fractions.
  const double au = (us - cx) * kStencilSub;
  const double av = (vs - cy) * kStencilSub;
  const int i0 = std::min(FloorToInt(au), kStencilSub - 1);
  const int j0 = std::min(FloorToInt(av), kStencilSub - 1);
  const double alpha = au - i0;
  const double beta = av - j0;
  const float* t00 = weights_.data() + TableOffset(i0, j0);
  const float* t10 = weights_.data() + TableOffset(i0 + 1, j0);
  const float* t01 = weights_.data() + TableOffset(i0, j0 + 1);
  const float* t11 = weights_.data() + TableOffset(i0 + 1, j0 + 1);
  // The four dot products S_pq = sum f w_pq: float lanes per row, double across rows. Inside
  // a square the same cells enter in the same order, so P is exactly bilinear there.
  double s00 = 0.0, s10 = 0.0, s01 = 0.0, s11 = 0.0;
  const int fx0 = f.ix0;
  const int fx1 = f.ix0 + f.nx;  // exclusive
  for (int row = 0; row < width_; ++row) {
    const int iy = cy - reach_ + row;
    if (iy < f.iy0 || iy >= f.iy0 + f.ny || first_[row] > last_[row]) continue;
    const int c0 = std::max(first_[row], fx0 - (cx - reach_));
    const int c1 = std::min(last_[row] + 1, fx1 - (cx - reach_));  // exclusive
    if (c0 >= c1) continue;
    // The run's first cell in the density row and in each table.
    const int n = c1 - c0;
    const float* fr = f.Row(iy) + (cx - reach_ + c0 - fx0);
    const int o = row * width_ + c0;
    const float* w00 = t00 + o;
    const float* w10 = t10 + o;
    const float* w01 = t01 + o;
    const float* w11 = t11 + o;
    int c = 0;
#if defined(__SSE2__)
    __m128 a00 = _mm_setzero_ps();
    __m128 a10 = _mm_setzero_ps();
    __m128 a01 = _mm_setzero_ps();
    __m128 a11 = _mm_setzero_ps();
    for (; c + 4 <= n; c += 4) {
      const __m128 fv = _mm_loadu_ps(fr + c);
      a00 = _mm_add_ps(a00, _mm_mul_ps(fv, _mm_loadu_ps(w00 + c)));
      a10 = _mm_add_ps(a10, _mm_mul_ps(fv, _mm_loadu_ps(w10 + c)));
      a01 = _mm_add_ps(a01, _mm_mul_ps(fv, _mm_loadu_ps(w01 + c)));
      a11 = _mm_add_ps(a11, _mm_mul_ps(fv, _mm_loadu_ps(w11 + c)));
    }
    alignas(16) float lanes[16];
    _mm_store_ps(lanes, a00);
    _mm_store_ps(lanes + 4, a10);
    _mm_store_ps(lanes + 8, a01);
    _mm_store_ps(lanes + 12, a11);
    auto fold = [&lanes](int k) {
      return (static_cast<double>(lanes[k]) + lanes[k + 1]) +
             (static_cast<double>(lanes[k + 2]) + lanes[k + 3]);
    };
    s00 += fold(0);
    s10 += fold(4);
    s01 += fold(8);
    s11 += fold(12);
#endif
    for (; c < n; ++c) {
      const double fv = fr[c];
      s00 += fv * w00[c];
      s10 += fv * w10[c];
      s01 += fv * w01[c];
      s11 += fv * w11[c];
    }
  }
  const double area = g.cell * g.cell;
  if (grad) {
    const double k = area * kStencilSub * inv_h;
    *grad = Eigen::Vector2d(k * ((1.0 - beta) * (s10 - s00) + beta * (s11 - s01)),
                            k * ((1.0 - alpha) * (s01 - s00) + alpha * (s11 - s10)));
  }
  return area * ((1.0 - beta) * ((1.0 - alpha) * s00 + alpha * s10) +
                 beta * ((1.0 - alpha) * s01 + alpha * s11));
}

void DiskStencils::NodeValues(const Box<float>& f, const GridGeometry& g, Box<float>* out) const {
  out->Reset(f.ix0 - reach_, f.iy0 - reach_, f.nx + 2 * reach_, f.ny + 2 * reach_);
  if (f.Empty()) return;
  // Node (x, y) takes weight t[row][col] of cell (x - R + col, y - R + row); looping over the
  // taps outermost makes the inner loop a plain saxpy over a density row.
  const float* t = weights_.data() + TableOffset(0, 0);
  for (int row = 0; row < width_; ++row) {
    for (int col = first_[row]; col <= last_[row]; ++col) {
      const float w = t[row * width_ + col];
      if (w == 0.0f) continue;
      for (int iy = f.iy0; iy < f.iy0 + f.ny; ++iy) {
        const float* src = f.Row(iy);
        float* dst = out->Row(iy + reach_ - row) + (2 * reach_ - col);
        for (int c = 0; c < f.nx; ++c) dst[c] += w * src[c];
      }
    }
  }
  const auto area = static_cast<float>(g.cell * g.cell);
  for (float& v : out->v) v *= area;
}

}  // namespace trackcover::sim::coverage_detail
