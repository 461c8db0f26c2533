#include "coverage/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "coverage/quadrature.hpp"
#include "coverage/spline.hpp"

namespace trackcover::sim::coverage_detail {

ProbabilityNodes DistributionNodes(const ScalarDistribution& d, int n) {
  ProbabilityNodes nodes;
  if (!(d.high > d.low) || n <= 1) {
    nodes.x = {d.high > d.low ? d.Quantile(0.5) : d.low};
    nodes.w = {1.0};
    return nodes;
  }
  const GaussRule rule = n <= kMaxCachedGaussNodes ? CachedGaussRule(n) : MakeGaussRule(n);
  const double mid = 0.5 * (d.low + d.high);
  const double half = 0.5 * (d.high - d.low);
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = mid + half * rule.x[i];
    const double w = rule.w[i] * d.Pdf(x);
    nodes.x.push_back(x);
    nodes.w.push_back(w);
    total += w;
  }
  // Renormalising removes the rule's tiny error on the pdf's own mass.
  for (double& w : nodes.w) w /= total;
  return nodes;
}

Box<double> DisplacementKernel(const ScalarDistribution& heading, const ScalarDistribution& speed,
                               double tau, double cell, double node_spacing) {
  Box<double> k;
  DisplacementKernelInto(heading, speed, tau, cell, node_spacing, &k);
  return k;
}

KernelNodeCounts KernelNodeCountsFor(const ScalarDistribution& heading,
                                     const ScalarDistribution& speed, double tau,
                                     double node_spacing) {
  const double reach = tau * std::max(speed.high, 0.0);
  return {2.0 + std::ceil(reach * std::max(heading.high - heading.low, 0.0) / node_spacing),
          2.0 + std::ceil(tau * std::max(speed.high - speed.low, 0.0) / node_spacing)};
}

void DisplacementKernelInto(const ScalarDistribution& heading, const ScalarDistribution& speed,
                            double tau, double cell, double node_spacing, Box<double>* kernel) {
  const KernelNodeCounts counts = KernelNodeCountsFor(heading, speed, tau, node_spacing);
  const ProbabilityNodes th = DistributionNodes(heading, static_cast<int>(counts.heading));
  const ProbabilityNodes sp = DistributionNodes(speed, static_cast<int>(counts.speed));

  // Bounding box of all deposits, in index units.
  int kx0 = std::numeric_limits<int>::max(), ky0 = kx0;
  int kx1 = std::numeric_limits<int>::min(), ky1 = kx1;
  for (double theta : th.x) {
    for (double v : sp.x) {
      const double px = tau * v * std::cos(theta) / cell;
      const double py = tau * v * std::sin(theta) / cell;
      kx0 = std::min(kx0, static_cast<int>(std::floor(px)) - 1);
      ky0 = std::min(ky0, static_cast<int>(std::floor(py)) - 1);
      kx1 = std::max(kx1, static_cast<int>(std::floor(px)) + 3);
      ky1 = std::max(ky1, static_cast<int>(std::floor(py)) + 3);
    }
  }
  Box<double>& k = *kernel;
  k.Reset(kx0, ky0, kx1 - kx0, ky1 - ky0);
  double wx[4], wy[4];
  for (std::size_t a = 0; a < th.x.size(); ++a) {
    const double c = std::cos(th.x[a]);
    const double s = std::sin(th.x[a]);
    for (std::size_t b = 0; b < sp.x.size(); ++b) {
      const double px = tau * sp.x[b] * c / cell;
      const double py = tau * sp.x[b] * s / cell;
      const double fx = std::floor(px);
      const double fy = std::floor(py);
      CubicWeights(px - fx, wx);
      CubicWeights(py - fy, wy);
      const double w = th.w[a] * sp.w[b];
      const int ix = static_cast<int>(fx) - 1;
      const int iy = static_cast<int>(fy) - 1;
      for (int q = 0; q < 4; ++q) {
        double* row = k.Row(iy + q) + (ix - k.ix0);
        const double wq = w * wy[q];
        for (int p = 0; p < 4; ++p) row[p] += wq * wx[p];
      }
    }
  }
}

template <typename T>
void ConvolveInto(const Box<T>& coef, const Box<T>& kernel, Box<T>* out_box) {
  if (coef.Empty() || kernel.Empty()) {
    out_box->Reset(0, 0, 0, 0);
    return;
  }
  Box<T>& out = *out_box;
  out.Reset(coef.ix0 + kernel.ix0, coef.iy0 + kernel.iy0, coef.nx + kernel.nx - 1,
            coef.ny + kernel.ny - 1);
  // The sector kernel is sparse: only the non-zero run of each of its rows costs anything.
  std::vector<int> first(kernel.ny), last(kernel.ny);
  for (int ky = 0; ky < kernel.ny; ++ky) {
    const T* krow = kernel.v.data() + static_cast<std::size_t>(ky) * kernel.nx;
    int a = 0;
    int b = kernel.nx - 1;
    while (a <= b && krow[a] == T{0}) ++a;
    while (b >= a && krow[b] == T{0}) --b;
    first[ky] = a;
    last[ky] = b;
  }
  const int n = coef.nx;
  // Row by row so one source row and one target row stay in L1 across the kernel row.
  for (int cy = 0; cy < coef.ny; ++cy) {
    const T* __restrict src = coef.v.data() + static_cast<std::size_t>(cy) * n;
    for (int ky = 0; ky < kernel.ny; ++ky) {
      const T* krow = kernel.v.data() + static_cast<std::size_t>(ky) * kernel.nx;
      T* dst_row = out.v.data() + static_cast<std::size_t>(cy + ky) * out.nx;
      for (int kx = first[ky]; kx <= last[ky]; ++kx) {
        const T kv = krow[kx];
        T* __restrict dst = dst_row + kx;
        for (int x = 0; x < n; ++x) dst[x] += kv * src[x];
      }
    }
  }
}

template void ConvolveInto(const Box<float>&, const Box<float>&, Box<float>*);
template void ConvolveInto(const Box<double>&, const Box<double>&, Box<double>*);

}  // namespace trackcover::sim::coverage_detail
