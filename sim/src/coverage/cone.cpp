#include "coverage/cone.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "coverage/quadrature.hpp"

namespace trackcover::sim::coverage_detail {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double WrapMinusPiPi(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

// A handful of breakpoints, kept on the stack.
struct Breaks {
  std::array<double, 16> v{};
  int n = 0;
  void Add(double x) {
    if (n < static_cast<int>(v.size())) v[n++] = x;
  }
};

}  // namespace

ConeIntegral::ConeIntegral(const ManeuverInterval& interval, double tau, double r,
                           int nodes_per_piece)
    : heading_(interval.heading),
      speed_(interval.speed),
      tau_(tau),
      r_(r),
      nodes_(std::clamp(nodes_per_piece, 1, kMaxCachedGaussNodes)),
      theta_lo_(interval.heading.low),
      theta_width_(std::clamp(interval.heading.high - interval.heading.low, 0.0, kTwoPi)) {}

double ConeIntegral::operator()(double dx, double dy) const {
  const double d = std::hypot(dx, dy);
  if (d <= InnerRadius()) return 1.0;
  if (d >= OuterRadius()) return 0.0;
  if (d + r_ <= tau_ * speed_.Low()) return 0.0;
  if (heading_.IsPoint()) return PointHeading(dx, dy);
  if (d == 0.0) return speed_.Cdf(r_ / tau_);

  // Heading offsets phi = theta - beta relative to the direction of d; the support is the arc
  // [a, a + width], the heading cone [-alpha, alpha] (every heading when x_j is in the disk).
  const double beta = std::atan2(dy, dx);
  const double a = WrapMinusPiPi(theta_lo_ - beta);
  const bool inside = d <= r_;

  // Kinks: where a speed bound's circle |w| = tau V_b meets the sensor circle, F_V leaves or
  // enters its support (heading-cone edges and support ends are segment ends already).
  Breaks kinks;
  const double bounds[2] = {speed_.Low(), speed_.High()};
  for (int b = 0; b < (speed_.IsPoint() ? 1 : 2); ++b) {
    const double rho = tau_ * bounds[b];
    if (rho <= 0.0) continue;
    const double c = (rho * rho + d * d - r_ * r_) / (2.0 * rho * d);
    if (c > -1.0 && c < 1.0) {
      const double p = std::acos(c);
      kinks.Add(p);
      kinks.Add(-p);
    }
  }
  // Inside but near the circle, v_hi(phi) bends sharply at phi = +-pi/2.
  if (inside) {
    kinks.Add(0.5 * kPi);
    kinks.Add(-0.5 * kPi);
  }

  double total = 0.0;
  auto segment = [&](double lo, double hi, double shift) {
    if (!(hi > lo)) return;
    const double theta0 = theta_lo_ - (a + shift);  // theta = theta0 + phi
    Breaks cuts;
    cuts.Add(lo);
    for (int k = 0; k < kinks.n; ++k) {
      for (double off : {0.0, kTwoPi}) {
        const double p = kinks.v[k] + off;
        if (p > lo && p < hi) cuts.Add(p);
      }
    }
    cuts.Add(hi);
    std::sort(cuts.v.begin(), cuts.v.begin() + cuts.n);
    for (int k = 0; k + 1 < cuts.n; ++k) {
      if (!(cuts.v[k + 1] > cuts.v[k])) continue;
      total += inside ? PieceInside(d, cuts.v[k], cuts.v[k + 1], theta0)
                      : PieceOutside(d, cuts.v[k], cuts.v[k + 1], theta0);
    }
  };
  if (inside) {
    segment(a, a + theta_width_, 0.0);
  } else {
    const double alpha = std::asin(r_ / d);
    for (double shift : {0.0, -kTwoPi}) {
      segment(std::max(a + shift, -alpha), std::min(a + theta_width_ + shift, alpha), shift);
    }
  }
  return std::clamp(total, 0.0, 1.0);
}

double ConeIntegral::PointHeading(double dx, double dy) const {
  // One heading: the speed interval is where the ray from x_j crosses the disk.
  const double ux = std::cos(theta_lo_);
  const double uy = std::sin(theta_lo_);
  const double along = ux * dx + uy * dy;
  const double across = ux * dy - uy * dx;
  if (std::abs(across) >= r_) return 0.0;
  const double q = std::sqrt(r_ * r_ - across * across);
  return SpeedMass((along - q) / tau_, (along + q) / tau_);
}

namespace {

// Quarter-angle substitution t = tan(x / 4), |x| <= pi/2: sin x and cos x are rational in t
// (no trigonometry per node) and the poles at t = +-i stay 2.4 half-widths from the nodes, so
// Gauss converges as fast as in x itself.
struct QuarterAngle {
  double sin_x;
  double cos_x;
  double dx_dt;
};
inline QuarterAngle FromQuarterTan(double t) {
  const double inv = 1.0 / (1.0 + t * t);
  const double s = 2.0 * t * inv;        // sin(x / 2)
  const double c = (1.0 - t * t) * inv;  // cos(x / 2)
  return {2.0 * s * c, c * c - s * s, 4.0 * inv};
}
// tan(x / 4) from sin x for |x| <= pi/2, without inverse trigonometry.
inline double QuarterTanFromSin(double sin_x) {
  const double cos_x = std::sqrt(std::max(1.0 - sin_x * sin_x, 0.0));
  const double c_half = std::sqrt(0.5 * (1.0 + cos_x));
  const double s_half = std::copysign(std::sqrt(std::max(0.5 * (1.0 - cos_x), 0.0)), sin_x);
  return s_half / (1.0 + c_half);
}

}  // namespace

int ConeIntegral::NodesFor(double width, double speed_span) const {
  double n = nodes_;
  if (!heading_.IsUniform()) n = std::max(n, std::ceil(6.0 * width / heading_.Scale()));
  if (!speed_.IsUniform()) n = std::max(n, std::ceil(6.0 * speed_span / speed_.Scale()));
  return static_cast<int>(std::min(n, static_cast<double>(kMaxCachedGaussNodes)));
}

double ConeIntegral::PieceOutside(double d, double phi1, double phi2, double theta0) const {
  // Substituting sin(phi) = (r / d) sin(gamma) turns the square-root edges of the heading
  // cone into smooth ones: q = r cos(gamma), dphi = q / (d cos phi) dgamma.
  const double k = r_ / d;
  const double t1 = QuarterTanFromSin(std::clamp(std::sin(phi1) / k, -1.0, 1.0));
  const double t2 = QuarterTanFromSin(std::clamp(std::sin(phi2) / k, -1.0, 1.0));
  const double tc = 0.5 * (t1 + t2);
  const double th = 0.5 * (t2 - t1);
  // Speed bounds and dphi/dt at t.
  auto at = [&](double t, double* v_lo, double* v_hi, double* sg) {
    const QuarterAngle g = FromQuarterTan(t);
    *sg = g.sin_x;
    const double dc = std::sqrt(std::max(d * d - r_ * r_ * g.sin_x * g.sin_x, 0.0));  // d cos phi
    const double q = r_ * g.cos_x;
    *v_lo = (dc - q) / tau_;
    *v_hi = (dc + q) / tau_;
    return dc > 0.0 ? g.dx_dt * q / dc : 0.0;
  };
  // Between kinks each speed bound stays on one side of the support: classify once.
  double v_lo, v_hi, sg;
  at(tc, &v_lo, &v_hi, &sg);
  if (v_hi <= speed_.Low() || v_lo >= speed_.High()) return 0.0;
  // Every speed detects: the heading mass of the piece, in closed form.
  if (v_lo <= speed_.Low() && v_hi >= speed_.High()) {
    return heading_.IsUniform() ? (phi2 - phi1) / theta_width_
                                : heading_.Cdf(theta0 + phi2) - heading_.Cdf(theta0 + phi1);
  }
  double span = 0.0;
  if (!speed_.IsUniform()) {
    // How far the speed bounds sweep over the piece (ends and middle).
    double lo1, hi1, lo2, hi2;
    at(t1, &lo1, &hi1, &sg);
    at(t2, &lo2, &hi2, &sg);
    span = std::max({std::abs(hi2 - hi1), std::abs(lo2 - lo1), std::abs(v_hi - hi1),
                     std::abs(v_hi - hi2), std::abs(v_lo - lo1), std::abs(v_lo - lo2)});
  }
  const int n = NodesFor(phi2 - phi1, span);
  const GaussRule& rule = CachedGaussRule(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double jac = at(tc + th * rule.x[i], &v_lo, &v_hi, &sg);
    double f = SpeedMass(v_lo, v_hi);
    if (heading_.IsUniform()) {
      f /= theta_width_;
    } else {
      f *= heading_.PdfInside(theta0 + std::asin(std::clamp(k * sg, -1.0, 1.0)));
    }
    sum += rule.w[i] * f * jac;
  }
  return sum * th;
}

double ConeIntegral::PieceInside(double d, double phi1, double phi2, double theta0) const {
  // x_j inside the disk: every heading works down to speed 0, so only F_V(v_hi) counts. The
  // piece lies in one half circle (cuts at +-pi/2): phi = m pi + psi with |psi| <= pi/2.
  const double m = std::round(0.5 * (phi1 + phi2) / kPi);
  const double sign = std::fmod(m, 2.0) == 0.0 ? 1.0 : -1.0;
  const double t1 = std::tan(0.25 * (phi1 - m * kPi));
  const double t2 = std::tan(0.25 * (phi2 - m * kPi));
  const double tc = 0.5 * (t1 + t2);
  const double th = 0.5 * (t2 - t1);
  auto v_hi_at = [&](double t, double* jac) {
    const QuarterAngle p = FromQuarterTan(t);
    const double sp = sign * p.sin_x;
    *jac = p.dx_dt;
    return (sign * d * p.cos_x + std::sqrt(std::max(r_ * r_ - d * d * sp * sp, 0.0))) / tau_;
  };
  double jac;
  const double v_mid = v_hi_at(tc, &jac);
  if (v_mid <= speed_.Low()) return 0.0;
  if (v_mid >= speed_.High()) {
    return heading_.IsUniform() ? (phi2 - phi1) / theta_width_
                                : heading_.Cdf(theta0 + phi2) - heading_.Cdf(theta0 + phi1);
  }
  double span = 0.0;
  if (!speed_.IsUniform()) {
    const double a = v_hi_at(t1, &jac);
    const double b = v_hi_at(t2, &jac);
    span = std::max({std::abs(b - a), std::abs(v_mid - a), std::abs(v_mid - b)});
  }
  const int n = NodesFor(phi2 - phi1, span);
  const GaussRule& rule = CachedGaussRule(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = tc + th * rule.x[i];
    const double v_hi = v_hi_at(t, &jac);
    double f = speed_.Cdf(v_hi);
    f *= heading_.IsUniform() ? 1.0 / theta_width_
                              : heading_.PdfInside(theta0 + m * kPi + 4.0 * std::atan(t));
    sum += rule.w[i] * f * jac;
  }
  return sum * th;
}

}  // namespace trackcover::sim::coverage_detail
