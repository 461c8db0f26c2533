#pragma once
// A truncated normal whose support lies on one side of its parent's mean, computed without
// cancellation or underflow. There Phi(b) - Phi(a) cancels (it rounds to 0 once a > 8.3, so the
// pdf became 0/0) and Phi itself underflows beyond 38 standard deviations. The support is
// reflected to lie above the mean, at standardised ends 0 < alpha < beta, and every quantity is
// scaled by exp(alpha^2 / 2), with E(t) = erfcx(t / sqrt 2) = exp(t^2 / 2) erfc(t / sqrt 2),
// which neither under- nor overflows:
//   mass   = exp(-alpha^2 / 2) M,      M = (E(alpha) - exp(-(beta^2 - alpha^2) / 2) E(beta)) / 2,
//   pdf(t) = exp(-(t^2 - alpha^2) / 2) / (sqrt(2 pi) M)                      (per unit of t),
//   cdf(t) = (E(alpha) - exp(-(t^2 - alpha^2) / 2) E(t)) / (2 M)             (from alpha),
// each mass a difference of two terms that are never close unless t is close to an end.
// ScalarDistribution (distribution.cpp) and the coverage model's FastPdf (coverage/pdf.hpp) use
// it for such supports and keep Phi(b) - Phi(a), exact enough there, for supports that hold
// the mean.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace trackcover::sim::normal_tail {

// erfcx(x) = exp(x^2) erfc(x) for x >= 0.
inline double Erfcx(double x) {
  if (x < 25.0) return std::exp(x * x) * std::erfc(x);  // erfc(25) = 8e-274: still normal
  // The asymptotic series 1 / (x sqrt pi) sum_n (-1)^n (2n - 1)!! / (2 x^2)^n: its tenth term
  // is below 1e-19 at x >= 25.
  const double inv = 0.5 / (x * x);
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n <= 10; ++n) {
    term *= -(2.0 * n - 1.0) * inv;
    sum += term;
  }
  return sum / (x * std::sqrt(std::numbers::pi));
}

// Whether the standardised support [a, b] (a < b) lies on one side of the mean.
inline bool OneSided(double a, double b) {
  return a > 0.0 || b < 0.0;
}

class Tail {
 public:
  // The standardised support [a, b] = [(low - mean) / sd, (high - mean) / sd], OneSided.
  Tail(double a, double b)
      : flip_(!(a > 0.0)),
        alpha_(flip_ ? -b : a),
        beta_(flip_ ? -a : b),
        e_alpha_(E(alpha_)),
        e_beta_scaled_(Scaled(beta_) * E(beta_)),
        m_(0.5 * (e_alpha_ - e_beta_scaled_)) {}

  // The density per unit of the standardised variable z, on the support.
  double Pdf(double z) const {
    const double t = flip_ ? -z : z;
    return Scaled(t) / (std::sqrt(2.0 * std::numbers::pi) * m_);
  }
  // P(Z <= z), in [0, 1]: the scaled mass between the support's lower end and z, which is
  // alpha's side unless the support was reflected (then beta's, and the mass lies above t).
  double Cdf(double z) const {
    const double t = std::clamp(flip_ ? -z : z, alpha_, beta_);
    const double above_t = Scaled(t) * E(t);
    const double mass = flip_ ? above_t - e_beta_scaled_ : e_alpha_ - above_t;
    return std::clamp(mass / (2.0 * m_), 0.0, 1.0);
  }
  // The z with Cdf(z) = u: Newton on log of the scaled tail mass, which is concave in t, so
  // from alpha it lands right of the root and then falls to it monotonically.
  double Quantile(double u) const {
    const double w = std::clamp(flip_ ? 1.0 - u : u, 0.0, 1.0);
    // The scaled mass above the answer, (1 - w) E(alpha) + w E(beta) exp(...): no cancellation.
    const double rest = (1.0 - w) * e_alpha_ + w * e_beta_scaled_;
    double t = alpha_;
    if (!(rest > 0.0)) {
      t = beta_;
    } else {
      const double target = std::log(rest);
      for (int iteration = 0; iteration < 100; ++iteration) {
        const double e = E(t);
        const double g = -0.5 * (t - alpha_) * (t + alpha_) + std::log(e);
        // g'(t) = -sqrt(2 / pi) / E(t).
        const double next =
            std::clamp(t + (g - target) * e / std::sqrt(2.0 / std::numbers::pi), alpha_, beta_);
        const bool done = std::abs(next - t) <= 1e-14 * (1.0 + std::abs(t));
        t = next;
        if (done) break;
      }
    }
    return flip_ ? -t : t;
  }
  // The mean and variance of the standardised variable.
  double Mean() const { return flip_ ? -MeanT() : MeanT(); }
  double Variance() const {
    const double mean = MeanT();
    const double v = 1.0 +
                     (alpha_ - beta_ * Scaled(beta_)) / (std::sqrt(2.0 * std::numbers::pi) * m_) -
                     mean * mean;
    // Rounding only: the variance of a law on [alpha, beta] is at most (beta - alpha)^2 / 4.
    return std::clamp(v, 0.0, 0.25 * (beta_ - alpha_) * (beta_ - alpha_));
  }
  // The end of the support nearest the mean, in standard deviations (> 0): the density falls by
  // e per 1 / alpha there, its scale when alpha > 1.
  double Alpha() const { return alpha_; }

 private:
  static double E(double t) { return Erfcx(t / std::numbers::sqrt2); }
  // exp(-(t^2 - alpha^2) / 2), the density relative to its value at alpha.
  double Scaled(double t) const { return std::exp(-0.5 * (t - alpha_) * (t + alpha_)); }
  double MeanT() const {
    return std::clamp((1.0 - Scaled(beta_)) / (std::sqrt(2.0 * std::numbers::pi) * m_), alpha_,
                      beta_);
  }

  bool flip_;
  double alpha_;
  double beta_;
  double e_alpha_;
  double e_beta_scaled_;  // exp(-(beta^2 - alpha^2) / 2) E(beta)
  double m_;              // the scaled mass M
};

}  // namespace trackcover::sim::normal_tail
