// The independent check of the coverage library: where the FoVs do not overlap, the empirical
// fraction of sampled tracks inside some FoV (metric 2) must equal sum_i P_d (metric 1, eq. 15)
// within its sampling error; where they overlap, eq. 15 counts the overlap twice.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "montecarlo_test_support.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/random.hpp"

using namespace trackcover;

namespace {

// Per step, a 4 x 5 lattice of sensors (spacing `spacing`) centred on the mean of `guide`
// tracks at t_k, so P_d is large enough to test; the guide tracks are not the test tracks.
std::vector<std::vector<Eigen::Vector2d>> LatticeOnTheTarget(const sim::Scenario& scenario,
                                                             double spacing, bool doubled) {
  const eval::TrackPositions guide = eval::SampleTrackPositions(scenario, 999, 500);
  std::vector<std::vector<Eigen::Vector2d>> sensors;
  for (const auto& row : guide) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& x : row) mean += x / static_cast<double>(row.size());
    std::vector<Eigen::Vector2d> positions;
    for (int i = 0; i < scenario.NumSensors(); ++i) {
      // doubled: sensors 2j and 2j+1 share a site, so every FoV overlaps another completely.
      const int site = doubled ? i / 2 : i;
      positions.push_back(mean + spacing * Eigen::Vector2d(site % 5 - 2.0, site / 5 - 1.5));
    }
    sensors.push_back(std::move(positions));
  }
  return sensors;
}

struct Measured {
  std::vector<double> pd_sum;
  eval::TrackCounts counts;
};

Measured Measure(const planners::PlanningContext& context,
                 const std::vector<std::vector<Eigen::Vector2d>>& sensors, int tracks) {
  const sim::Scenario& scenario = context.scenario();
  std::vector<double> radii;
  for (const sim::SensorSpec& s : scenario.sensors) radii.push_back(s.fov_radius);
  Measured measured;
  const sim::NetworkPositions steps(sensors.begin() + 1, sensors.end());
  context.WorldStepCoverage().Objective(steps, radii, nullptr, &measured.pd_sum);
  measured.counts = eval::CountTracks(sensors, radii,
                                      eval::SampleTrackPositions(scenario, scenario.seed, tracks));
  return measured;
}

}  // namespace

TEST_CASE("without FoV overlap the fraction of tracks inside a FoV matches sum_i P_d",
          "[montecarlo][metrics]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  const sim::Scenario& scenario = context.scenario();
  const int m = 20000;
  const auto sensors = LatticeOnTheTarget(scenario, 11.0, false);  // 11 m > r_i + r_l = 10 m
  std::vector<double> radii(scenario.NumSensors(), scenario.sensors[0].fov_radius);
  for (std::size_t k = 1; k < sensors.size(); ++k) {
    REQUIRE(planners::MaxSeparationViolation(sensors[k], radii) == 0.0);
  }
  const Measured measured = Measure(context, sensors, m);
  int tested = 0;
  double worst_z = 0.0;
  double chi_square = 0.0;
  for (std::size_t k = 0; k < measured.pd_sum.size(); ++k) {
    CHECK(measured.counts.excess[k] == 0);  // disjoint FoVs: no track is in two at once
    const double p = measured.pd_sum[k];
    const double empirical = static_cast<double>(measured.counts.inside[k]) / m;
    if (p < 0.01) continue;  // too few hits for a normal approximation
    const double se = std::sqrt(p * (1.0 - p) / m);
    const double z = (empirical - p) / se;
    worst_z = std::max(worst_z, std::abs(z));
    chi_square += z * z;
    ++tested;
    CHECK(std::abs(z) < 4.5);
  }
  INFO("tested steps " << tested << ", worst |z| " << worst_z << ", mean z^2 "
                       << chi_square / tested);
  REQUIRE(tested >= 50);  // the lattice really sits on the target for most of the horizon
  // Mean z^2 is 1 for exact P_d; a biased evaluator inflates it (correlated steps: loose bound).
  CHECK(chi_square / tested < 2.0);
}

TEST_CASE("with overlapping FoVs eq. 15 exceeds the union by exactly the double count",
          "[montecarlo][metrics]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  const int m = 20000;
  const Measured measured = Measure(context, LatticeOnTheTarget(context.scenario(), 11.0, true), m);
  double analytic = 0.0, inside = 0.0, counted = 0.0;
  for (std::size_t k = 0; k < measured.pd_sum.size(); ++k) {
    analytic += measured.pd_sum[k];
    inside += static_cast<double>(measured.counts.inside[k]) / m;
    counted += static_cast<double>(measured.counts.inside[k] + measured.counts.excess[k]) / m;
    // Pairs share a site, so every track inside one FoV of a pair is inside both.
    CHECK(measured.counts.excess[k] == measured.counts.inside[k]);
  }
  const double steps = static_cast<double>(measured.pd_sum.size());
  // The number of FoVs holding a track is what eq. 15 sums, overlap or not.
  CHECK(counted / steps == Approx(analytic / steps).epsilon(0.03));
  CHECK(inside / steps == Approx(0.5 * analytic / steps).epsilon(0.03));
}

TEST_CASE("CountTracks equals a brute-force count over all sensors and tracks",
          "[montecarlo][metrics]") {
  std::mt19937_64 rng(11);
  const int steps = 30, n = 7, m = 400;
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) radii.push_back(2.0 + 3.0 * sim::UniformOpen01(rng));
  auto uniform = [&] {
    return Eigen::Vector2d(40.0 * sim::UniformOpen01(rng), 30.0 * sim::UniformOpen01(rng));
  };
  std::vector<std::vector<Eigen::Vector2d>> sensors(steps + 1);
  eval::TrackPositions targets(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    for (int i = 0; i < n; ++i) sensors[k].push_back(uniform());
    for (int j = 0; j < m; ++j) targets[k].push_back(uniform());
  }
  sensors[5][1] = sensors[5][2];                                   // an exact overlap
  targets[6][3] = sensors[6][0] + Eigen::Vector2d(radii[0], 0.0);  // exactly on a FoV's rim
  eval::DetectionRecord record;
  const eval::TrackCounts counts = eval::CountTracks(sensors, radii, targets, &record);
  // Given reports (as a sensor with P_d < 1 makes them, later than the first step inside):
  // kept steps are counted after them.
  eval::DetectionRecord given;
  for (int j = 0; j < m; ++j) given.first_report.push_back(static_cast<std::uint64_t>(j % 7) * 4);
  CHECK(eval::CountTracks(sensors, radii, targets, &given).inside == counts.inside);
  std::vector<std::uint64_t> first(m, 0), kept(m, 0), kept_given(m, 0);
  std::vector<char> seen(m, 0);
  std::uint64_t detected = 0;
  for (int k = 1; k <= steps; ++k) {
    std::uint64_t inside = 0, excess = 0;
    for (int j = 0; j < m; ++j) {
      int holding = 0;
      for (int i = 0; i < n; ++i) {
        if ((sensors[k][i] - targets[k][j]).squaredNorm() <= radii[i] * radii[i]) ++holding;
      }
      if (holding > 0) {
        ++inside;
        excess += holding - 1;
        if (!seen[j]) {
          seen[j] = 1;
          ++detected;
          first[j] = k;
        } else {
          ++kept[j];
        }
        const std::uint64_t report = given.first_report[j];
        if (report > 0 && static_cast<std::uint64_t>(k) > report) ++kept_given[j];
      }
    }
    CHECK(counts.inside[k - 1] == inside);
    CHECK(counts.excess[k - 1] == excess);
    CHECK(counts.detected[k - 1] == detected);
  }
  CHECK(record.first_report == first);
  CHECK(record.kept_steps == kept);
  CHECK(given.kept_steps == kept_given);
  CHECK(std::count(first.begin(), first.end(), 0) < m);  // not vacuous
}
