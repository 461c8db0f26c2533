#include "coverage/marginal.hpp"

#include <algorithm>

#include "coverage/belief_build.hpp"
#include "coverage/disk.hpp"
#include "coverage/kernel.hpp"
#include "coverage/spline.hpp"

namespace trackcover::sim::coverage_detail {
namespace {

// Cubic-spline prefilter reach on the coarse grid: beyond the trimmed borders, whose values
// are negligible already, 0.268^4 ~ 5e-3 of them is left out.
constexpr int kCoarsePad = 4;

}  // namespace

Rect MarginalBuilder::Compute(double t) {
  const IntervalTime at = LocateTime(model_.target, t);
  const GridGeometry& g = model_.grid;
  if (at.tau == 0.0) {
    conv_values_ = ToBox(model_.beliefs[at.j]);
    values_ = &conv_values_;
    return Extent(conv_values_);
  }
  const ManeuverInterval& in = model_.target.intervals[at.j];
  const int c = model_.coarsening;
  const double coarse_cell = c * g.cell;
  DisplacementKernelInto(in.heading, in.speed, at.tau, coarse_cell, 0.5 * coarse_cell, &kernel64_);
  CastInto(kernel64_, &kernel_);
  ConvolveInto(model_.coarse_coef[at.j], kernel_, &conv_);
  const double budget = kMarginalTrimMass / g.CellArea();
  if (c == 1) {
    CastInto(conv_, &conv_values_);
    values_ = &conv_values_;
    return TrimmedRect(conv_values_, GridRect(g), budget);
  }
  // Coarse grid: node i is fine node 2 i. Interpolate back to the fine grid by its spline.
  const Rect coarse_grid{0, 0, (g.nx - 1) / 2 + 1, (g.ny - 1) / 2 + 1};
  const Rect kept =
      TrimmedRect(conv_, coarse_grid, 0.1 * kMarginalTrimMass / (coarse_cell * coarse_cell));
  CubicPrefilterInto(conv_, kept, kCoarsePad, &coef_);
  UpsampleTwiceInto(coef_, &mid_, &fine_);
  values_ = &fine_;
  return TrimmedRect(fine_, GridRect(g), budget);
}

Box<float> SharpenedForDisk(const Box<double>& values, const Rect& r, double flush_relative) {
  if (r.x1 <= r.x0 || r.y1 <= r.y0) return Box<float>{};
  // Every entry is written below: no zero fill first (a pass over fresh pages).
  Box<float> out;
  out.Reshape(r.x0 - 1, r.y0 - 1, r.x1 - r.x0 + 2, r.y1 - r.y0 + 2);
  // f restricted to r: zero outside it.
  auto f = [&](int ix, int iy) {
    return ix >= r.x0 && ix < r.x1 && iy >= r.y0 && iy < r.y1 ? values.At(ix, iy) : 0.0;
  };
  const double c = 0.5 * kEdgeBlurVariance;
  float largest = 0.0f;
  for (int iy = out.iy0; iy < out.iy0 + out.ny; ++iy) {
    float* dst = out.Row(iy);
    const bool inner_row = iy - 1 >= r.y0 && iy + 1 < r.y1;
    const double* mid = inner_row ? values.Row(iy) - values.ix0 : nullptr;
    const double* up = inner_row ? values.Row(iy - 1) - values.ix0 : nullptr;
    const double* down = inner_row ? values.Row(iy + 1) - values.ix0 : nullptr;
    for (int ix = out.ix0; ix < out.ix0 + out.nx; ++ix) {
      double v, lap;
      if (inner_row && ix - 1 >= r.x0 && ix + 1 < r.x1) {
        v = mid[ix];
        lap = mid[ix - 1] + mid[ix + 1] + up[ix] + down[ix] - 4.0 * v;
      } else {
        v = f(ix, iy);
        lap = f(ix - 1, iy) + f(ix + 1, iy) + f(ix, iy - 1) + f(ix, iy + 1) - 4.0 * v;
      }
      const float x = static_cast<float>(v - c * lap);
      dst[ix - out.ix0] = x;
      largest = std::max(largest, std::abs(x));
    }
  }
  FlushNegligible(&out, flush_relative * largest);
  return out;
}

}  // namespace trackcover::sim::coverage_detail
