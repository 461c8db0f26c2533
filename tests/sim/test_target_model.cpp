#include <catch2/catch.hpp>
#include <cmath>

#include "support/paper_model.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_model.hpp"

using namespace trackcover;

namespace {

// Exact first and second moments of one interval's displacement V dt [cos T, sin T] for
// uniform T on [a, b]: the independent path the sampler is checked against.
struct DisplacementMoments {
  Eigen::Vector2d mean;
  Eigen::Matrix2d covariance;
};

DisplacementMoments Moments(const sim::ManeuverInterval& in) {
  const double a = in.heading.low, b = in.heading.high, w = b - a;
  const double e_cos = (std::sin(b) - std::sin(a)) / w;
  const double e_sin = (std::cos(a) - std::cos(b)) / w;
  const double e_cos2 = 0.5 + (std::sin(2 * b) - std::sin(2 * a)) / (4 * w);
  const double e_sin2 = 1.0 - e_cos2;
  const double e_cs = (std::cos(2 * a) - std::cos(2 * b)) / (4 * w);
  const double dt = in.Duration();
  const double ev = in.speed.Mean();
  const double ev2 = in.speed.Variance() + ev * ev;
  DisplacementMoments m;
  m.mean = dt * ev * Eigen::Vector2d(e_cos, e_sin);
  Eigen::Matrix2d second;
  second << e_cos2, e_cs, e_cs, e_sin2;
  m.covariance = dt * dt * ev2 * second - m.mean * m.mean.transpose();
  return m;
}

}  // namespace

TEST_CASE("sampled tracks reproduce the Markov model's moments at every maneuvering time",
          "[target]") {
  const sim::TargetModel model = testing::PaperTableOneModel();
  constexpr int kTracks = 100000;
  const int m = static_cast<int>(model.intervals.size());
  std::vector<Eigen::Vector2d> sum(m + 1, Eigen::Vector2d::Zero());
  std::vector<Eigen::Matrix2d> sum_outer(m + 1, Eigen::Matrix2d::Zero());
  std::mt19937_64 rng = sim::MakeStream(11, sim::kStreamTargetTrack);
  for (int t = 0; t < kTracks; ++t) {
    const sim::TargetTrack track = sim::SampleTrack(model, rng);
    for (int j = 0; j <= m; ++j) {
      sum[j] += track.waypoints[j];
      sum_outer[j] += track.waypoints[j] * track.waypoints[j].transpose();
    }
  }
  // x_{j+1} = x_j + D_j with D_j independent of x_j: means and covariances add.
  Eigen::Vector2d mean = model.initial_mean;
  Eigen::Matrix2d covariance = model.initial_covariance;
  for (int j = 0; j <= m; ++j) {
    const Eigen::Vector2d sample_mean = sum[j] / kTracks;
    const Eigen::Matrix2d sample_cov =
        sum_outer[j] / kTracks - sample_mean * sample_mean.transpose();
    for (int c = 0; c < 2; ++c) {
      const double standard_error = std::sqrt(covariance(c, c) / kTracks);
      CHECK(std::abs(sample_mean[c] - mean[c]) < 4.0 * standard_error);
      CHECK(sample_cov(c, c) == Approx(covariance(c, c)).epsilon(0.03));
    }
    CHECK(std::abs(sample_cov(0, 1) - covariance(0, 1)) <
          0.03 * std::sqrt(covariance(0, 0) * covariance(1, 1)));
    if (j < m) {
      const DisplacementMoments d = Moments(model.intervals[j]);
      mean += d.mean;
      covariance += d.covariance;
    }
  }
}

TEST_CASE("a full initial covariance is sampled through its Cholesky factor", "[target]") {
  sim::TargetModel model = testing::PaperTableOneModel();
  model.initial_covariance << 9.0, -4.0, -4.0, 4.0;
  std::mt19937_64 rng = sim::MakeStream(3, sim::kStreamTargetTrack);
  constexpr int kTracks = 100000;
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  for (int t = 0; t < kTracks; ++t) {
    const Eigen::Vector2d d = sim::SampleTrack(model, rng).waypoints[0] - model.initial_mean;
    outer += d * d.transpose();
  }
  outer /= kTracks;
  CHECK(outer(0, 0) == Approx(9.0).epsilon(0.03));
  CHECK(outer(1, 1) == Approx(4.0).epsilon(0.03));
  CHECK(outer(0, 1) == Approx(-4.0).epsilon(0.04));
}

TEST_CASE("a track's position is exact and continuous across maneuvering times", "[target]") {
  const sim::TargetModel model = testing::PaperTableOneModel();
  std::mt19937_64 rng(42);
  const sim::TargetTrack track = sim::SampleTrack(model, rng);
  for (std::size_t j = 0; j < track.times.size(); ++j) {
    const Eigen::Vector2d at = track.PositionAt(track.times[j]);
    CHECK((at - track.waypoints[j]).norm() < 1e-9);
    const Eigen::Vector2d before = track.PositionAt(track.times[j] - 1e-7);
    CHECK((at - before).norm() < 1e-5);
  }
  // Constant velocity inside an interval: the midpoint is the mean of the ends.
  const Eigen::Vector2d mid = track.PositionAt(25.0);
  CHECK((mid - 0.5 * (track.waypoints[2] + track.waypoints[3])).norm() < 1e-9);
  CHECK(model.IntervalAt(0.0) == 0);
  CHECK(model.IntervalAt(10.0) == 0);  // (t_j, t_{j+1}] semantics
  CHECK(model.IntervalAt(10.0001) == 1);
  CHECK(model.IntervalAt(50.0) == 4);
}

TEST_CASE("the same stream gives the same track", "[target]") {
  const sim::TargetModel model = testing::PaperTableOneModel();
  auto a = sim::MakeStream(9, sim::kStreamTargetTrack, 2);
  auto b = sim::MakeStream(9, sim::kStreamTargetTrack, 2);
  const sim::TargetTrack ta = sim::SampleTrack(model, a);
  const sim::TargetTrack tb = sim::SampleTrack(model, b);
  CHECK(ta.waypoints == tb.waypoints);
  CHECK(ta.headings == tb.headings);
}
