#pragma once
// Cubic B-spline interpolation of grid values (Unser's recursive prefilter): C2 and exact to
// fourth order, so a belief resolved at 3 cells per standard deviation interpolates to ~1e-4,
// and its derivatives are those of the function evaluated (needed for exact gradients).
#include "coverage/box.hpp"

namespace trackcover::sim::coverage_detail {

// Coefficients c with sum_k c[k] B3(x - k) = values at every node, for values that are zero
// outside their box. The coefficient box is the value box grown by `pad` nodes per side;
// pad = 20 leaves a relative error of 0.268^20 ~ 4e-12 from the cut-off tails.
Box<double> CubicPrefilter(const Box<double>& values, int pad = 20);
// The same for the values of `values` inside `r`, into a reused box.
template <typename T>
void CubicPrefilterInto(const Box<T>& values, const Rect& r, int pad, Box<double>* coef);
extern template void CubicPrefilterInto(const Box<float>&, const Rect&, int, Box<double>*);
extern template void CubicPrefilterInto(const Box<double>&, const Rect&, int, Box<double>*);

// Value and gradient (per index unit) of the spline at (u, v) in global index units.
struct SplineSample {
  double value = 0.0;
  double du = 0.0;
  double dv = 0.0;
};
SplineSample EvalCubicSpline(const Box<double>& coef, double u, double v);

// The four cubic B-spline weights of taps floor(u) - 1 .. floor(u) + 2 at fraction t, and
// their derivatives.
inline void CubicWeights(double t, double w[4]) {
  const double s = 1.0 - t;
  const double t2 = t * t;
  const double t3 = t2 * t;
  w[0] = s * s * s / 6.0;
  w[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  w[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  w[3] = t3 / 6.0;
}
inline void CubicWeightDerivatives(double t, double d[4]) {
  const double s = 1.0 - t;
  d[0] = -0.5 * s * s;
  d[1] = (1.5 * t - 2.0) * t;
  d[2] = (-1.5 * t + 1.0) * t + 0.5;
  d[3] = 0.5 * t * t;
}

// Values on the grid of half the spacing (fine node 2i sits on coarse node i) from coarse
// spline coefficients, into reused boxes (`mid` is scratch); `out` covers the spline's whole
// support.
void UpsampleTwiceInto(const Box<double>& coarse_coef, Box<double>* mid, Box<double>* out);

// Every other node, starting at global index 0: exact for beliefs band-limited well below
// the coarse Nyquist frequency (the Gaussian x1 makes every belief so).
Box<double> DecimateTwice(const Box<double>& fine_values);

}  // namespace trackcover::sim::coverage_detail
