#include "trackcover/sim/distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "trackcover/sim/normal_tail.hpp"
#include "trackcover/sim/random.hpp"

namespace trackcover::sim {
namespace {

double NormalPdf(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}
double NormalCdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

// Acklam's rational approximation refined by one Halley step: ~1e-15 relative.
double NormalQuantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p > 1.0 - 0.02425) {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else {
    const double q = p - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = NormalCdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

// A support on one side of the mean goes through normal_tail.hpp (Phi(b) - Phi(a) cancels
// there); one that holds the mean keeps the plain formulas below.
std::optional<normal_tail::Tail> TailOf(const ScalarDistribution& d) {
  const double a = (d.low - d.mean) / d.sd;
  const double b = (d.high - d.mean) / d.sd;
  if (d.kind != DistributionKind::kTruncatedNormal || !(d.high > d.low) ||
      !normal_tail::OneSided(a, b)) {
    return std::nullopt;
  }
  return normal_tail::Tail(a, b);
}

}  // namespace

ScalarDistribution ScalarDistribution::Uniform(double low, double high) {
  ScalarDistribution d;
  d.kind = DistributionKind::kUniform;
  d.low = low;
  d.high = high;
  d.mean = 0.5 * (low + high);
  d.sd = (high - low) / std::sqrt(12.0);
  return d;
}

ScalarDistribution ScalarDistribution::TruncatedNormal(double mean, double sd, double low,
                                                       double high) {
  ScalarDistribution d;
  d.kind = DistributionKind::kTruncatedNormal;
  d.low = low;
  d.high = high;
  d.mean = mean;
  d.sd = sd;
  return d;
}

double ScalarDistribution::Pdf(double x) const {
  if (x < low || x > high || high <= low) return 0.0;
  if (kind == DistributionKind::kUniform) return 1.0 / (high - low);
  if (const auto tail = TailOf(*this)) return tail->Pdf((x - mean) / sd) / sd;
  const double mass = NormalCdf((high - mean) / sd) - NormalCdf((low - mean) / sd);
  return NormalPdf((x - mean) / sd) / (sd * mass);
}

double ScalarDistribution::Cdf(double x) const {
  if (x >= high) return 1.0;
  if (x < low) return 0.0;
  if (kind == DistributionKind::kUniform) return (x - low) / (high - low);
  if (const auto tail = TailOf(*this)) return tail->Cdf((x - mean) / sd);
  const double c_low = NormalCdf((low - mean) / sd);
  const double mass = NormalCdf((high - mean) / sd) - c_low;
  return std::clamp((NormalCdf((x - mean) / sd) - c_low) / mass, 0.0, 1.0);
}

double ScalarDistribution::Mean() const {
  if (kind == DistributionKind::kUniform || high <= low) return 0.5 * (low + high);
  if (const auto tail = TailOf(*this)) return std::clamp(mean + sd * tail->Mean(), low, high);
  const double a = (low - mean) / sd;
  const double b = (high - mean) / sd;
  const double mass = NormalCdf(b) - NormalCdf(a);
  return mean + sd * (NormalPdf(a) - NormalPdf(b)) / mass;
}

double ScalarDistribution::Variance() const {
  if (high <= low) return 0.0;
  if (kind == DistributionKind::kUniform) return (high - low) * (high - low) / 12.0;
  if (const auto tail = TailOf(*this)) return sd * sd * tail->Variance();
  const double a = (low - mean) / sd;
  const double b = (high - mean) / sd;
  const double mass = NormalCdf(b) - NormalCdf(a);
  const double r = (NormalPdf(a) - NormalPdf(b)) / mass;
  return sd * sd * (1.0 + (a * NormalPdf(a) - b * NormalPdf(b)) / mass - r * r);
}

double ScalarDistribution::Quantile(double u) const {
  if (high <= low) return low;
  if (kind == DistributionKind::kUniform) return low + u * (high - low);
  if (const auto tail = TailOf(*this)) return std::clamp(mean + sd * tail->Quantile(u), low, high);
  const double c_low = NormalCdf((low - mean) / sd);
  const double c_high = NormalCdf((high - mean) / sd);
  const double p = c_low + u * (c_high - c_low);
  double x;
  if (p <= 0.0 || p >= 1.0 || c_high - c_low < 1e-300) {
    x = low + u * (high - low);  // p rounded to an end of (0, 1): the shape there is flat enough
  } else {
    x = mean + sd * NormalQuantile(p);
  }
  return std::clamp(x, low, high);
}

double ScalarDistribution::Sample(std::mt19937_64& rng) const {
  return Quantile(UniformOpen01(rng));
}

}  // namespace trackcover::sim
