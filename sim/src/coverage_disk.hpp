#pragma once
// Integral of a grid density over a disk whose edge is a linear ramp one cell wide:
//   P(s) = sum_c h^2 f_c w(|x_c - s|),  w = 1 inside r_e - h/2, 0 beyond r_e + h/2,
// with r_e^2 = r^2 - h^2/12 so the ramp's area is exactly pi r^2. P is continuous in s and
// its gradient, h sum_{edge cells} f_c (x_c - s) / |x_c - s|, is exactly that of P.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "coverage_box.hpp"
#include "trackcover/sim/belief.hpp"

namespace trackcover::sim::coverage_detail {

// The ramp integrates f blurred across the edge by a uniform of width h: to second order the
// integral of f + (h^2/24) Laplacian(f) over the disk. Storing f - (h^2/24) Laplacian(f)
// (5-point stencil) cancels that term, so the ramp sum matches the disk integral of f to
// O(h^4) instead of O(h^2); the box grows by one node per side.
inline Box<double> SharpenForRampDisk(const Box<double>& f) {
  Box<double> out = SubBox(f, f.ix0 - 1, f.iy0 - 1, f.ix0 + f.nx + 1, f.iy0 + f.ny + 1);
  const Box<double> src = out;
  for (int iy = out.iy0; iy < out.iy0 + out.ny; ++iy) {
    double* row = out.Row(iy);
    for (int ix = out.ix0; ix < out.ix0 + out.nx; ++ix) {
      const double c = src.At(ix, iy);
      const double lap = src.At(ix - 1, iy) + src.At(ix + 1, iy) + src.At(ix, iy - 1) +
                         src.At(ix, iy + 1) - 4.0 * c;
      row[ix - out.ix0] = c - lap / 24.0;
    }
  }
  return out;
}

template <typename T>
double RampDiskIntegral(const Box<T>& f, const GridGeometry& g, const Eigen::Vector2d& s, double r,
                        Eigen::Vector2d* grad) {
  const double h = g.cell;
  const double re = std::sqrt(std::max(r * r - h * h / 12.0, 0.0));
  const double outer = re + 0.5 * h;
  const double inner = std::max(re - 0.5 * h, 0.0);
  const double inner2 = (re - 0.5 * h) > 0.0 ? inner * inner : -1.0;
  const double outer2 = outer * outer;
  const double us = (s.x() - g.x0) / h;
  const double vs = (s.y() - g.y0) / h;
  const double reach = outer / h;
  const int y0 = std::max(static_cast<int>(std::ceil(vs - reach)), f.iy0);
  const int y1 = std::min(static_cast<int>(std::floor(vs + reach)), f.iy0 + f.ny - 1);
  double core = 0.0;  // sum of f over cells fully inside
  double edge = 0.0;  // sum of w f over the ramp
  double gx = 0.0;
  double gy = 0.0;
  const int fx1 = f.ix0 + f.nx - 1;
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = (iy - vs) * h;
    const double dy2 = dy * dy;
    if (dy2 >= outer2) continue;
    const double half_out = std::sqrt(outer2 - dy2) / h;
    const int xa = std::max(static_cast<int>(std::ceil(us - half_out)), f.ix0);
    const int xb = std::min(static_cast<int>(std::floor(us + half_out)), fx1);
    if (xa > xb) continue;
    // Columns [ia, ib] are strictly inside the ramp's inner circle.
    int ia = xb + 1;
    int ib = xb;
    if (dy2 < inner2) {
      const double half_in = std::sqrt(inner2 - dy2) / h;
      ia = std::max(static_cast<int>(std::floor(us - half_in)) + 1, xa);
      ib = std::min(static_cast<int>(std::ceil(us + half_in)) - 1, xb);
      if (ia > ib) {
        ia = xb + 1;
        ib = xb;
      }
    }
    const T* row = f.Row(iy) - f.ix0;
    auto ramp = [&](int ix) {
      const double dx = (ix - us) * h;
      const double d2 = dx * dx + dy2;
      if (d2 >= outer2) return;
      const double d = std::sqrt(d2);
      const double fv = static_cast<double>(row[ix]);
      if (d <= inner) {
        core += fv;
        return;
      }
      edge += fv * (outer - d) / h;
      if (d > 0.0) {
        gx += fv * dx / d;
        gy += fv * dy / d;
      }
    };
    for (int ix = xa; ix < std::min(ia, xb + 1); ++ix) ramp(ix);
    double run = 0.0;
    for (int ix = ia; ix <= ib; ++ix) run += static_cast<double>(row[ix]);
    core += run;
    for (int ix = std::max(ib + 1, ia); ix <= xb; ++ix) ramp(ix);
  }
  if (grad) *grad = Eigen::Vector2d(h * gx, h * gy);
  return h * h * (core + edge);
}

}  // namespace trackcover::sim::coverage_detail
