#pragma once
// Scalar pdfs for the target's heading and speed in one maneuvering interval (Table I uses
// uniform ones; truncated normal is the common alternative in tracking practice).
#include <random>

namespace trackcover::sim {

enum class DistributionKind { kUniform, kTruncatedNormal };

// Support is always the closed interval [low, high]; for a truncated normal, mean and sd are
// those of the untruncated parent. low == high is a point mass (allowed: a known speed).
struct ScalarDistribution {
  DistributionKind kind = DistributionKind::kUniform;
  double low = 0.0;
  double high = 1.0;
  double mean = 0.5;  // truncated normal only
  double sd = 1.0;    // truncated normal only

  static ScalarDistribution Uniform(double low, double high);
  static ScalarDistribution TruncatedNormal(double mean, double sd, double low, double high);

  double Pdf(double x) const;
  double Cdf(double x) const;  // 0 below low, 1 at and above high
  double Mean() const;
  double Variance() const;
  double Width() const { return high - low; }
  // Inverse-CDF sampling from one uniform draw: one draw per sample keeps streams aligned
  // across distribution kinds, so changing a pdf does not shift the other random numbers.
  double Sample(std::mt19937_64& rng) const;
  double Quantile(double u) const;
};

}  // namespace trackcover::sim
