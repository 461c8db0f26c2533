#pragma once
// ScalarDistribution's pdf and cdf with the truncation constants computed once: the cone
// integral evaluates them millions of times per P_d. Same formulas as distribution.cpp (a
// support on one side of the mean through normal_tail.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "trackcover/sim/distribution.hpp"
#include "trackcover/sim/normal_tail.hpp"

namespace trackcover::sim::coverage_detail {

class FastPdf {
 public:
  explicit FastPdf(const ScalarDistribution& d)
      : kind_(d.kind), low_(d.low), high_(d.high), mean_(d.mean), sd_(d.sd) {
    point_ = !(high_ > low_);
    if (!point_ && kind_ == DistributionKind::kTruncatedNormal) {
      const double a = (low_ - mean_) / sd_;
      const double b = (high_ - mean_) / sd_;
      if (normal_tail::OneSided(a, b)) {
        tail_.emplace(a, b);  // Phi(b) - Phi(a) would cancel
      } else {
        c_low_ = Phi(a);
        mass_ = Phi(b) - c_low_;
      }
    }
  }
  bool IsPoint() const { return point_; }
  bool IsUniform() const { return point_ || kind_ == DistributionKind::kUniform; }
  double Low() const { return low_; }
  double High() const { return high_; }
  double Width() const { return high_ - low_; }
  // The scale on which the density varies: the parent sd, or the support for a uniform; a
  // support alpha > 1 sd from the mean falls by e per sd / alpha.
  double Scale() const {
    if (kind_ == DistributionKind::kUniform) return high_ - low_;
    return tail_ ? sd_ / std::max(1.0, tail_->Alpha()) : sd_;
  }

  // Density on the support (the caller guarantees x is in it); uniform: a constant.
  double PdfInside(double x) const {
    if (kind_ == DistributionKind::kUniform) return 1.0 / (high_ - low_);
    const double z = (x - mean_) / sd_;
    if (tail_) return tail_->Pdf(z) / sd_;
    return std::exp(-0.5 * z * z) / (std::sqrt(2.0 * std::numbers::pi) * sd_ * mass_);
  }
  double Cdf(double x) const {
    if (x >= high_) return 1.0;
    if (x < low_) return 0.0;
    if (kind_ == DistributionKind::kUniform) return (x - low_) / (high_ - low_);
    if (tail_) return tail_->Cdf((x - mean_) / sd_);
    return std::clamp((Phi((x - mean_) / sd_) - c_low_) / mass_, 0.0, 1.0);
  }

 private:
  static double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
  DistributionKind kind_;
  double low_, high_, mean_, sd_;
  bool point_ = false;
  double c_low_ = 0.0;
  double mass_ = 1.0;
  std::optional<normal_tail::Tail> tail_;  // a support on one side of the mean
};

}  // namespace trackcover::sim::coverage_detail
