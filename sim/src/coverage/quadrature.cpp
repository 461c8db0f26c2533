#include "coverage/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace trackcover::sim::coverage_detail {

GaussRule MakeGaussRule(int n) {
  if (n < 1) throw std::invalid_argument("MakeGaussRule: need at least one node");
  GaussRule rule;
  rule.x.assign(n, 0.0);
  rule.w.assign(n, 0.0);
  const int half = (n + 1) / 2;
  for (int i = 0; i < half; ++i) {
    // Tricomi's initial guess, then Newton: converges in a handful of steps for any n.
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0;
      double p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.x[i] = -z;
    rule.x[n - 1 - i] = z;
    const double w = 2.0 / ((1.0 - z * z) * dp * dp);
    rule.w[i] = w;
    rule.w[n - 1 - i] = w;
  }
  if (n % 2 == 1) rule.x[n / 2] = 0.0;
  return rule;
}

const GaussRule& CachedGaussRule(int n) {
  static const std::array<GaussRule, kMaxCachedGaussNodes + 1> rules = [] {
    std::array<GaussRule, kMaxCachedGaussNodes + 1> all;
    for (int k = 1; k <= kMaxCachedGaussNodes; ++k) all[k] = MakeGaussRule(k);
    return all;
  }();
  if (n < 1 || n > kMaxCachedGaussNodes) {
    throw std::out_of_range("CachedGaussRule: node count out of range");
  }
  return rules[n];
}

}  // namespace trackcover::sim::coverage_detail
