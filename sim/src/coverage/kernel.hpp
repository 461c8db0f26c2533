#pragma once
// The displacement of one maneuvering interval, tau V [cos T, sin T], as a convolution kernel
// acting on cubic-spline coefficients: out(y) = E[f(y - tau V u(T))] with f the belief's
// spline, so pushing a belief forward conserves mass exactly and adds no numerical diffusion.
#include "coverage/box.hpp"
#include "trackcover/sim/distribution.hpp"

namespace trackcover::sim::coverage_detail {

// One variable of a product quadrature: nodes and probability weights summing to 1.
struct ProbabilityNodes {
  std::vector<double> x;
  std::vector<double> w;
};

// Gauss-Legendre nodes on the support weighted by the pdf, renormalised; a point mass (or a
// zero-width support) gives one node. `n` is the node count for a proper support.
ProbabilityNodes DistributionNodes(const ScalarDistribution& d, int n);

// Quadrature nodes per variable of DisplacementKernel: enough that neighbouring deposits are at
// most `node_spacing` apart in displacement. Doubles, so a size check can run before the
// counts become ints (resources.cpp).
struct KernelNodeCounts {
  double heading = 0.0;
  double speed = 0.0;
};
KernelNodeCounts KernelNodeCountsFor(const ScalarDistribution& heading,
                                     const ScalarDistribution& speed, double tau,
                                     double node_spacing);

// Kernel K with out = sum_k K[k] c[. - k] for grid spacing `cell`: the heading/speed product
// quadrature spaced at most `node_spacing` metres apart in displacement, each node deposited
// with its four-by-four cubic B-spline weights.
Box<double> DisplacementKernel(const ScalarDistribution& heading, const ScalarDistribution& speed,
                               double tau, double cell, double node_spacing);
void DisplacementKernelInto(const ScalarDistribution& heading, const ScalarDistribution& speed,
                            double tau, double cell, double node_spacing, Box<double>* kernel);

// Full discrete convolution of coefficients with a kernel (boxes add); float for the fast
// path's many time marginals, double for the beliefs.
template <typename T>
void ConvolveInto(const Box<T>& coef, const Box<T>& kernel, Box<T>* out);
extern template void ConvolveInto(const Box<float>&, const Box<float>&, Box<float>*);
extern template void ConvolveInto(const Box<double>&, const Box<double>&, Box<double>*);
template <typename T>
Box<T> Convolve(const Box<T>& coef, const Box<T>& kernel) {
  Box<T> out;
  ConvolveInto(coef, kernel, &out);
  return out;
}

}  // namespace trackcover::sim::coverage_detail
