#pragma once
// Gauss-Legendre rules: the coverage integrals are smooth between known kinks, so a Gauss rule
// per smooth piece gives near machine precision with few nodes.
#include <vector>

namespace trackcover::sim::coverage_detail {

struct GaussRule {
  std::vector<double> x;  // nodes on [-1, 1], ascending
  std::vector<double> w;  // weights, summing to 2
};

inline constexpr int kMaxCachedGaussNodes = 64;

// Computes an n-node rule (Newton on the Legendre recurrence), n >= 1.
GaussRule MakeGaussRule(int n);

// Rules with 1..kMaxCachedGaussNodes nodes, built once and immutable afterwards.
const GaussRule& CachedGaussRule(int n);

}  // namespace trackcover::sim::coverage_detail
