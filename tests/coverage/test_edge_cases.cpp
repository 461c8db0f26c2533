// Edge cases of P_d: no mass nearby, t -> t_j with the disk on the mean (origin inside),
// disks straddling the region's boundary, a heading support across +-pi, point masses.
#include <catch2/catch.hpp>
#include <limits>
#include <numbers>

#include "coverage_support.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

TEST_CASE("a sensor far from all mass: p = 0, gradient 0, nothing NaN", "[coverage][edge]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::FastCoverage fast(model, {0.0, 5.0, 25.0, 50.0});
  const Eigen::Vector2d spots[] = {{590.0, 290.0}, {-1e5, 3e4}, {20.0, 100.0}};
  for (int k = 0; k < fast.NumTimes(); ++k) {
    for (const Eigen::Vector2d& s : spots) {
      Eigen::Vector2d ge(1.0, 1.0);
      Eigen::Vector2d gf(1.0, 1.0);
      CHECK(model.ExactPd(fast.Times()[k], s, 5.0, &ge) == 0.0);
      CHECK(fast.Pd(k, s, 5.0, &gf) == 0.0);
      CHECK(ge == Eigen::Vector2d::Zero());
      CHECK(gf == Eigen::Vector2d::Zero());
    }
  }
  // Degenerate input is answered, not propagated.
  Eigen::Vector2d g;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(model.ExactPd(5.0, Eigen::Vector2d(nan, 0.0), 5.0, &g) == 0.0);
  CHECK(g.allFinite());
  CHECK(model.ExactPd(5.0, Eigen::Vector2d(120.0, 80.0), 0.0, &g) == 0.0);
  CHECK_THROWS_AS(model.ExactPd(-1.0, Eigen::Vector2d(20.0, 180.0), 5.0), std::out_of_range);
  CHECK_THROWS_AS(model.ExactPd(50.5, Eigen::Vector2d(20.0, 180.0), 5.0), std::out_of_range);
  CHECK_THROWS_AS(sim::FastCoverage(model, {51.0}), std::out_of_range);
}

TEST_CASE("disk on the mean as t -> t_j: the origin-inside case is continuous",
          "[coverage][edge]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::TargetModel target = testing::PaperTableOneModel();
  // t = T0: the Gaussian's mass within r of its mean, 1 - exp(-r^2 / (2 sigma^2)).
  for (double r : {2.0, 5.0, 9.0}) {
    Eigen::Vector2d g;
    const double p = model.ExactPd(0.0, target.initial_mean, r, &g);
    CHECK(p == Approx(1.0 - std::exp(-r * r / 20.0)).margin(2e-4));
    CHECK(g.norm() < 1e-3);  // symmetric: no pull
  }
  // At every maneuvering time, approaching from the right (tau -> 0+ of interval j, where
  // x_j inside the disk means every heading detects at small enough speed) must meet the value
  // at t_j itself, which interval j - 1 computes through its own cone at tau = 10 s.
  for (int j = 0; j < 5; ++j) {
    const double tj = target.intervals[j].start;
    const Eigen::Vector2d s = testing::AnalyticMoments(target, tj).mean;
    const double at = model.ExactPd(tj, s, 5.0);
    INFO("t_j = " << tj << ": P(t_j) = " << at);
    REQUIRE(at > 1e-3);
    for (double dt : {1e-9, 1e-6, 1e-3}) {
      Eigen::Vector2d g;
      const double p = model.ExactPd(tj + dt, s, 5.0, &g);
      CHECK(std::isfinite(p));
      CHECK(g.allFinite());
      CHECK(p == Approx(at).epsilon(2e-3 + 20.0 * dt));
    }
  }
}

TEST_CASE("disks straddling the region boundary see the mass beyond it", "[coverage][edge]") {
  // The target crosses x = 300 during interval 2 (10, 20]: cut the region there.
  const sim::Region region{0.0, 300.0, -150.0, 300.0};
  const sim::CoverageModel model = testing::PaperCoverageModel(40.0, region);
  const sim::TargetModel target = testing::PaperTableOneModel();
  std::vector<testing::Query> queries;
  for (double t : {17.0, 19.0, 20.0}) {
    const double y = testing::AnalyticMoments(target, t).mean.y();
    queries.push_back({t, Eigen::Vector2d(300.0, y), 15.0});       // half outside
    queries.push_back({t, Eigen::Vector2d(300.0, y + 6.0), 5.0});  // half outside, small
  }
  const auto sampled = testing::SampleDetection(target, queries, 300000, 31);
  std::vector<double> times;
  for (const auto& q : queries) times.push_back(q.t);
  const sim::FastCoverage fast(model, times);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const double exact = model.ExactPd(queries[q].t, queries[q].s, queries[q].r);
    const double quick = fast.Pd(static_cast<int>(q), queries[q].s, queries[q].r);
    INFO("t " << queries[q].t << " r " << queries[q].r << ": sampled " << sampled[q].p << " exact "
              << exact << " fast " << quick);
    REQUIRE(sampled[q].p > 0.002);
    CHECK(std::abs(exact - sampled[q].p) <= std::max(3.0 * sampled[q].se, 0.01 * sampled[q].p));
    CHECK(std::abs(quick - exact) <= 0.02 * exact);
  }
  // Beyond the grid (region + margin) nothing is known: a disk there reports only what the
  // grid holds, never more than the truth.
  const Eigen::Vector2d outside(345.0, testing::AnalyticMoments(target, 20.0).mean.y());
  const auto truth = testing::SampleDetection(target, {{20.0, outside, 10.0}}, 300000, 32);
  const double cut = model.ExactPd(20.0, outside, 10.0);
  CHECK(cut < truth[0].p);
  CHECK(cut >= 0.0);
}

TEST_CASE("heading support across +-pi (open_field_normal.yaml): exact vs sampling, gradients",
          "[coverage][edge]") {
  const sim::Scenario scenario = testing::LoadShippedScenario("open_field_normal.yaml");
  const sim::TargetModel& target = scenario.targets[0].model;
  REQUIRE(target.intervals[0].heading.low < std::numbers::pi);
  REQUIRE(target.intervals[0].heading.high > std::numbers::pi);
  const sim::CoverageModel model = sim::CoverageModel::Build(scenario);
  std::vector<testing::Query> queries;
  for (double t : {0.5, 3.0, 7.0, 10.0, 16.0, 25.0, 33.0}) {
    const testing::Moments m = testing::AnalyticMoments(target, t);
    queries.push_back({t, m.mean, 8.0});
    queries.push_back({t, m.mean + Eigen::Vector2d(std::sqrt(m.cov(0, 0)), 0.0), 6.0});
  }
  const auto sampled = testing::SampleDetection(target, queries, 300000, 33);
  std::vector<double> times;
  for (const auto& q : queries) times.push_back(q.t);
  const sim::FastCoverage fast(model, times);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    Eigen::Vector2d g;
    const double exact = model.ExactPd(queries[q].t, queries[q].s, queries[q].r, &g);
    const double quick = fast.Pd(static_cast<int>(q), queries[q].s, queries[q].r);
    INFO("t " << queries[q].t << " r " << queries[q].r << ": sampled " << sampled[q].p << " exact "
              << exact << " fast " << quick);
    REQUIRE(sampled[q].p > 0.005);
    CHECK(std::abs(exact - sampled[q].p) <= std::max(3.0 * sampled[q].se, 0.01 * sampled[q].p));
    CHECK(std::abs(quick - exact) <= 0.02 * exact);
    const double eps = 1e-4;
    const Eigen::Vector2d fd(
        (model.ExactPd(queries[q].t, queries[q].s + Eigen::Vector2d(eps, 0), queries[q].r) -
         model.ExactPd(queries[q].t, queries[q].s - Eigen::Vector2d(eps, 0), queries[q].r)) /
            (2 * eps),
        (model.ExactPd(queries[q].t, queries[q].s + Eigen::Vector2d(0, eps), queries[q].r) -
         model.ExactPd(queries[q].t, queries[q].s - Eigen::Vector2d(0, eps), queries[q].r)) /
            (2 * eps));
    CHECK((g - fd).norm() <= 1e-4 * g.norm() + 1e-9);
  }
}

TEST_CASE("point-mass heading and speed: the Gaussian shifted by v tau", "[coverage][edge]") {
  sim::TargetModel target;
  target.initial_mean = {50.0, 50.0};
  target.initial_covariance = Eigen::Matrix2d::Identity() * 9.0;
  sim::ManeuverInterval in;
  in.start = 0.0;
  in.end = 10.0;
  in.heading = sim::ScalarDistribution::Uniform(0.6, 0.6);
  in.speed = sim::ScalarDistribution::Uniform(4.0, 4.0);
  target.intervals = {in, in};
  target.intervals[1].start = 10.0;
  target.intervals[1].end = 20.0;
  sim::CoverageSettings settings;
  settings.cell_size = 1.0;
  settings.margin = 20.0;
  const sim::CoverageModel model =
      sim::CoverageModel::Build(target, sim::Region{0.0, 200.0, 0.0, 200.0}, settings);
  const sim::FastCoverage fast(model, {3.0, 12.5});
  for (int k = 0; k < 2; ++k) {
    const double t = fast.Times()[k];
    const Eigen::Vector2d centre =
        target.initial_mean + 4.0 * t * Eigen::Vector2d(std::cos(0.6), std::sin(0.6));
    for (double r : {3.0, 6.0}) {
      const double expected = 1.0 - std::exp(-r * r / 18.0);
      CHECK(model.ExactPd(t, centre, r) == Approx(expected).margin(5e-4));
      CHECK(fast.Pd(k, centre, r) == Approx(expected).epsilon(0.01));
    }
  }
}
