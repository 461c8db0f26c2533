// The heading/velocity cone integral G(d) (inner integrals of eq. 14) against a direct,
// kink-unaware evaluation of the same integral on a very fine heading grid: every case of
// READING-NOTES.md (origin inside the disk, negative lower speed bound, wrap-around at +-pi,
// uniform and truncated-normal pdfs) plus point masses and a full-circle heading.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "coverage/cone.hpp"
#include "trackcover/sim/random.hpp"

using namespace trackcover;
using sim::ScalarDistribution;

namespace {

constexpr double kPi = std::numbers::pi;

// int f_Theta(theta) [F_V(v_hi) - F_V(max(v_lo, 0))] dtheta straight from the paper's
// velocity-cone bounds, midpoint rule over the heading support.
double DirectG(const sim::ManeuverInterval& in, double tau, double r, double dx, double dy) {
  auto speed_mass = [&](double theta) {
    const double ux = std::cos(theta);
    const double uy = std::sin(theta);
    const double across = ux * dy - uy * dx;
    if (std::abs(across) > r) return 0.0;
    const double along = ux * dx + uy * dy;
    const double q = std::sqrt(r * r - across * across);
    const double lo = (along - q) / tau;
    const double hi = (along + q) / tau;
    return in.speed.Cdf(hi) - (lo > 0.0 ? in.speed.Cdf(lo) : 0.0);
  };
  if (!(in.heading.high > in.heading.low)) return speed_mass(in.heading.low);
  constexpr int kNodes = 50000;
  const double width = in.heading.high - in.heading.low;
  double sum = 0.0;
  double mass = 0.0;
  for (int i = 0; i < kNodes; ++i) {
    const double theta = in.heading.low + (i + 0.5) / kNodes * width;
    const double p = in.heading.Pdf(theta);
    sum += p * speed_mass(theta);
    mass += p;
  }
  return sum / mass;
}

sim::ManeuverInterval Interval(ScalarDistribution heading, ScalarDistribution speed) {
  sim::ManeuverInterval in;
  in.start = 0.0;
  in.end = 10.0;
  in.heading = heading;
  in.speed = speed;
  return in;
}

// Points around the tau-scaled displacement sector, including its inside, its edges and the
// origin (where the segment origin x_j lies inside the sensor disk).
std::vector<Eigen::Vector2d> ProbePoints(const sim::ManeuverInterval& in, double tau, double r,
                                         int count, std::uint64_t seed) {
  std::mt19937_64 rng = sim::MakeStream(seed, sim::kStreamSampling);
  std::vector<Eigen::Vector2d> pts = {Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3 * r, 0.2 * r),
                                      Eigen::Vector2d(r, 0.0), Eigen::Vector2d(0.0, -0.999 * r)};
  const double width = in.heading.high - in.heading.low;
  for (int k = 0; k < count; ++k) {
    const double theta = in.heading.low + (1.4 * sim::UniformOpen01(rng) - 0.2) * width;
    const double v =
        in.speed.low + (1.4 * sim::UniformOpen01(rng) - 0.2) * (in.speed.high - in.speed.low);
    // Half the probes anywhere near the sector, half with the sensor circle passing through it
    // (partial overlaps even when the sector is much smaller than the disk).
    const double jitter = k % 2 == 0 ? 1.5 * r * (2.0 * sim::UniformOpen01(rng) - 1.0)
                                     : r * (0.97 + 0.06 * sim::UniformOpen01(rng));
    const double a = 2.0 * kPi * sim::UniformOpen01(rng);
    pts.emplace_back(tau * v * std::cos(theta) + jitter * std::cos(a),
                     tau * v * std::sin(theta) + jitter * std::sin(a));
  }
  return pts;
}

void CheckAgainstDirect(const sim::ManeuverInterval& in, double tau, double r, std::uint64_t seed) {
  const sim::coverage_detail::ConeIntegral cone(in, tau, r, 6);
  int non_trivial = 0;
  for (const Eigen::Vector2d& d : ProbePoints(in, tau, r, 40, seed)) {
    const double direct = DirectG(in, tau, r, d.x(), d.y());
    const double g = cone(d.x(), d.y());
    INFO("tau " << tau << " r " << r << " d = (" << d.x() << ", " << d.y() << "): G " << g
                << " direct " << direct);
    CHECK(std::isfinite(g));
    CHECK(g >= 0.0);
    CHECK(g <= 1.0);
    CHECK(std::abs(g - direct) < 2e-5);
    non_trivial += direct > 1e-3 && direct < 0.999 ? 1 : 0;
  }
  CHECK(non_trivial >= 10);  // the probes really exercise partial overlaps
}

}  // namespace

TEST_CASE("cone integral, uniform pdfs of Table I, small and large tau", "[coverage][cone]") {
  const auto in = Interval(ScalarDistribution::Uniform(-kPi / 3, -kPi / 6),
                           ScalarDistribution::Uniform(13.0, 16.0));
  for (double tau : {0.05, 0.3, 2.0, 10.0}) CheckAgainstDirect(in, tau, 5.0, 1);
  CheckAgainstDirect(in, 1.0, 20.0, 2);  // disk wider than the sector: x_j often inside
}

TEST_CASE("cone integral, heading support across +-pi", "[coverage][cone]") {
  const auto uniform = Interval(ScalarDistribution::Uniform(5 * kPi / 6, 7 * kPi / 6),
                                ScalarDistribution::Uniform(5.0, 11.0));
  for (double tau : {0.5, 4.0}) CheckAgainstDirect(uniform, tau, 6.0, 3);
  const auto normal =
      Interval(ScalarDistribution::TruncatedNormal(kPi, kPi / 12, 5 * kPi / 6, 7 * kPi / 6),
               ScalarDistribution::TruncatedNormal(8.0, 1.0, 5.0, 11.0));
  for (double tau : {0.5, 4.0}) CheckAgainstDirect(normal, tau, 6.0, 4);
}

TEST_CASE("cone integral, speed support from 0 (negative lower bound of the velocity cone)",
          "[coverage][cone]") {
  const auto in = Interval(ScalarDistribution::TruncatedNormal(2.3, 0.35, 1.57, 3.14),
                           ScalarDistribution::TruncatedNormal(7.0, 2.0, 0.0, 12.0));
  for (double tau : {0.2, 1.0, 6.0}) CheckAgainstDirect(in, tau, 8.0, 5);
}

TEST_CASE("cone integral, point masses and a full-circle heading", "[coverage][cone]") {
  CheckAgainstDirect(
      Interval(ScalarDistribution::Uniform(0.4, 0.4), ScalarDistribution::Uniform(10.0, 14.0)), 3.0,
      5.0, 6);
  CheckAgainstDirect(
      Interval(ScalarDistribution::Uniform(-0.5, 0.9), ScalarDistribution::Uniform(12.0, 12.0)),
      3.0, 5.0, 7);
  CheckAgainstDirect(
      Interval(ScalarDistribution::Uniform(-kPi, kPi), ScalarDistribution::Uniform(2.0, 4.0)), 2.0,
      3.0, 8);
}
