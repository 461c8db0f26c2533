// FastCoverage bookkeeping: objective and per-time sums, determinism across thread counts,
// stored densities, memory report, and the scenario-driven grid choice.
#include <catch2/catch.hpp>

#include "coverage_support.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

TEST_CASE("objective is the time average of the summed P_d", "[coverage][fast]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const std::vector<double> times = {1.0, 11.0, 26.0, 47.0};
  const sim::FastCoverage fast(model, times);
  const sim::TargetModel target = testing::PaperTableOneModel();
  sim::NetworkPositions positions;
  for (double t : times) {
    const Eigen::Vector2d m = testing::AnalyticMoments(target, t).mean;
    positions.push_back({m, m + Eigen::Vector2d(12.0, 0.0), m + Eigen::Vector2d(0.0, -30.0)});
  }
  const std::vector<double> radii = {5.0, 5.0, 10.0};
  sim::NetworkPositions grad;
  std::vector<double> per_time;
  const double j = fast.Objective(positions, radii, &grad, &per_time);
  double total = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    double sum = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
      Eigen::Vector2d g;
      sum += fast.Pd(static_cast<int>(k), positions[k][i], radii[i], &g);
      CHECK((grad[k][i] - g / times.size()).norm() < 1e-15);
    }
    CHECK(per_time[k] == Approx(sum).epsilon(1e-14));
    total += sum;
  }
  CHECK(j == Approx(total / times.size()).epsilon(1e-14));
  CHECK(j > 0.05);
  // Exact and fast objectives agree as their P_d do.
  CHECK(model.ExactObjective(times, positions, radii) == Approx(j).epsilon(0.01));
  CHECK_THROWS_AS(fast.Objective({positions[0]}, radii), std::invalid_argument);
  CHECK_THROWS_AS(fast.Objective(positions, {5.0}), std::invalid_argument);
}

TEST_CASE("precomputation gives identical results on 1 and 2 threads", "[coverage][fast]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  std::vector<double> times;
  for (int k = 0; k <= 50; ++k) times.push_back(static_cast<double>(k));
  const sim::FastCoverage one(model, times, 1);
  const sim::FastCoverage two(model, times, 2);
  REQUIRE(one.NumTimes() == two.NumTimes());
  for (int k = 0; k < one.NumTimes(); ++k) {
    const sim::DensityGrid a = one.Density(k);
    const sim::DensityGrid b = two.Density(k);
    REQUIRE(a.values == b.values);
    CHECK(a.ix0 == b.ix0);
    CHECK(a.iy0 == b.iy0);
  }
  CHECK(one.MemoryBytes() == two.MemoryBytes());
}

TEST_CASE("stored time marginals: mass, mean and the edge-compensated covariance",
          "[coverage][fast]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::TargetModel target = testing::PaperTableOneModel();
  const std::vector<double> times = {0.0, 4.0, 10.0, 18.5, 33.0, 50.0};
  const sim::FastCoverage fast(model, times);
  CHECK(fast.MemoryBytes() > 6 * 10000 * sizeof(float));
  for (int k = 0; k < fast.NumTimes(); ++k) {
    const sim::DensityGrid d = fast.Density(k);
    const sim::DensityGrid f = model.MarginalDensity(times[k]);
    const testing::Moments m = testing::AnalyticMoments(target, times[k]);
    INFO("t = " << times[k]);
    CHECK(d.Mass() == Approx(1.0).margin(1e-5));
    CHECK(f.Mass() == Approx(1.0).margin(1e-5));
    CHECK((f.Mean() - m.mean).norm() < 1e-4 * m.mean.norm());
    CHECK((f.Covariance() - m.cov).norm() < 1e-3 * m.cov.norm() + 1e-3);
    // The stored copy is sharpened by (h^2 / 8) lap f for the disk edge: variance - h^2 / 4.
    CHECK((d.Mean() - m.mean).norm() < 1e-4 * m.mean.norm());
    const Eigen::Matrix2d expected = m.cov - 0.25 * Eigen::Matrix2d::Identity();
    CHECK((d.Covariance() - expected).norm() < 1e-3 * m.cov.norm() + 1e-3);
  }
}

TEST_CASE("grid settings come from the scenario or its coverage block", "[coverage][fast]") {
  sim::Scenario scenario = testing::PaperFig5Scenario();
  sim::CoverageSettings chosen = sim::CoverageSettings::FromScenario(scenario);
  CHECK(chosen.cell_size == Approx(1.0));  // r / 5 = 1 m is finer than sigma / 3 = 1.05 m
  CHECK(chosen.margin == Approx(60.0));    // 10% of the 600 m side
  scenario.coverage.cell_size = 2.0;
  scenario.coverage.margin = 25.0;
  chosen = sim::CoverageSettings::FromScenario(scenario);
  CHECK(chosen.cell_size == 2.0);
  CHECK(chosen.margin == 25.0);
  const sim::CoverageModel model = sim::CoverageModel::Build(scenario);
  CHECK(model.Grid().cell == 2.0);
  CHECK(model.Grid().x0 == Approx(-25.0));
  CHECK(model.Grid().y0 == Approx(-175.0));
  CHECK(model.PrecomputeSeconds() > 0.0);
  sim::CoverageSettings bad;
  bad.cell_size = 0.0;
  CHECK_THROWS_AS(sim::CoverageModel::Build(scenario.targets[0].model, scenario.region, bad),
                  std::invalid_argument);
}

TEST_CASE("densities given otherwise are stored as the prior's; sums add P_d", "[coverage][fast]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const std::vector<double> times = {11.0, 26.0};
  const sim::FastCoverage fast(model, times);
  std::vector<sim::DensityGrid> densities;
  for (double t : times) densities.push_back(model.MarginalDensity(t));
  const sim::FastCoverage given = sim::FastCoverage::FromDensities(model.Grid(), times, densities);
  const sim::FastCoverage sum = sim::FastCoverage::Sum({fast, given}, {2.0, 0.5});
  CHECK(given.PdBound() == 1.0);
  CHECK(sum.PdBound() == 2.5);
  const sim::TargetModel target = testing::PaperTableOneModel();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d m = testing::AnalyticMoments(target, times[k]).mean;
    for (const Eigen::Vector2d& s : {m, Eigen::Vector2d(m + Eigen::Vector2d(8.0, -3.0))}) {
      Eigen::Vector2d g1, g2, gs;
      const double p = fast.Pd(k, s, 10.0, &g1);
      // MarginalDensity is the unsharpened marginal: stored by FromDensities as the prior's.
      CHECK(given.Pd(k, s, 10.0, &g2) == Approx(p).epsilon(1e-5));
      CHECK((g2 - g1).norm() < 1e-5 * (1.0 + g1.norm()));
      CHECK(sum.Pd(k, s, 10.0, &gs) == Approx(2.5 * p).epsilon(1e-5));
      CHECK((gs - (2.0 * g1 + 0.5 * g2)).norm() < 1e-5 * (1.0 + g1.norm()));
    }
  }
  // A disk holding both targets' mass reports more than 1: the expected number of targets.
  CHECK(sum.Pd(0, testing::AnalyticMoments(target, times[0]).mean, 200.0) > 2.4);
  CHECK_THROWS_AS(sim::FastCoverage::FromDensities(model.Grid(), times, {densities[0]}),
                  std::invalid_argument);
  const sim::FastCoverage other(model, {11.0});
  CHECK_THROWS_AS(sim::FastCoverage::Sum({fast, other}, {1.0, 1.0}), std::invalid_argument);
}
