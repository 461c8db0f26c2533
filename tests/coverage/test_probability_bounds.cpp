// P_d is a probability, and a correct one at the edges of its inputs: a disk that holds all the
// mass gives that mass at any radius (in bounded time, on the exact and the fast path), rounding
// never takes P_d out of [0, 1] nor a sum of them below 0, and a truncated normal far in a tail
// of its parent gives the P_d its sampled tracks do.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <vector>

#include "coverage_support.hpp"
#include "support/workload.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

TEST_CASE("P_d at huge radii: a disk holding all the mass gives the mass, in bounded time",
          "[coverage][bounds]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const std::vector<double> times = {10.0, 35.0};
  const sim::FastCoverage fast(model, times);
  // Nothing has left the grid by then: the mass is 1 to ~1e-9.
  const std::vector<sim::BeliefMass>& mass = model.MassReport();
  REQUIRE(mass.back().mass_lost < 1e-9);
  const Eigen::Vector2d s(150.0, 100.0);
  for (int k = 0; k < 2; ++k) {
    for (double r : {1000.0, 1e6, 1e20}) {
      INFO("t = " << times[k] << ", r = " << r);
      Eigen::Vector2d ge(1.0, 1.0), gf(1.0, 1.0);
      const double exact = model.ExactPd(times[k], s, r, &ge);
      const double quick = fast.Pd(k, s, r, &gf);
      CHECK(exact <= 1.0);
      CHECK(exact == Approx(1.0).margin(1e-6));
      CHECK(ge == Eigen::Vector2d::Zero());
      CHECK(quick <= 1.0);
      CHECK(quick == Approx(1.0).margin(1e-6));
      CHECK(gf.norm() < 1e-9);
    }
  }
  // A huge disk whose edge crosses the mass, from a million metres away: the edge is a line
  // x = 100 m there, and both paths integrate the same density on its right.
  const Eigen::Vector2d far(1e6 + 100.0, 180.0);
  const double exact = model.ExactPd(10.0, far, 1e6);
  const double quick = fast.Pd(0, far, 1e6);
  INFO("exact " << exact << ", fast " << quick);
  CHECK(exact > 0.1);
  CHECK(exact < 0.9);
  CHECK(std::abs(exact - quick) <= 0.01 * exact);
  // And one that holds nearly all of it: the quadrature's excess over 1 is clamped.
  CHECK(model.ExactPd(10.0, Eigen::Vector2d(1e6, 180.0), 1e6) <= 1.0);
}

TEST_CASE("fast P_d stays in [0, 1] and per-time sums >= 0 at the edges of the mass",
          "[coverage][bounds]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const std::vector<double> times = {0.1, 5.0, 15.0, 25.0, 35.0, 45.0, 50.0};
  const sim::FastCoverage fast(model, times);
  // A 3 m lattice over the grid: it crosses the sharpened marginals' slightly negative fringe
  // (f - (h^2/8) lap f just outside the mass), where disks summed to -1e-10 before the clamp.
  // The fringe is where P_d is 0 (clamped) but its gradient is not: 20 such sensors per time
  // make a network whose per-time sums are pd_vs_time.csv's rows.
  constexpr std::size_t kSensors = 20;
  int touched = 0;
  sim::NetworkPositions fringe(times.size());
  for (int k = 0; k < fast.NumTimes(); ++k) {
    for (double x = -60.0; x <= 660.0; x += 3.0) {
      for (double y = -210.0; y <= 360.0; y += 3.0) {
        Eigen::Vector2d grad;
        const double p = fast.Pd(k, Eigen::Vector2d(x, y), 5.0, &grad);
        CHECK((p >= 0.0 && p <= 1.0));
        touched += p > 0.0 ? 1 : 0;
        if (p <= 0.0 && grad != Eigen::Vector2d::Zero() && fringe[k].size() < kSensors) {
          fringe[k].push_back({x, y});
        }
      }
    }
    REQUIRE(fringe[k].size() == kSensors);
  }
  CHECK(touched > 100);
  std::vector<double> per_time;
  fast.Objective(fringe, std::vector<double>(kSensors, 5.0), nullptr, &per_time);
  for (double sum : per_time) CHECK(sum >= 0.0);
}

TEST_CASE("a truncated normal far in a tail: exact P_d matches sampled tracks, fast within 2%",
          "[coverage][bounds][sampling]") {
  // Table I with interval 1's speed 13-16 sd above its normal's mean (mean 0, sd 1, as in the
  // issue: Phi(16) - Phi(13) rounds to 0) and interval 2's heading 12-16 sd below its mean.
  sim::TargetModel target = testing::PaperTableOneModel();
  target.intervals[0].speed = sim::ScalarDistribution::TruncatedNormal(0.0, 1.0, 13.0, 16.0);
  target.intervals[1].heading = sim::ScalarDistribution::TruncatedNormal(0.0, 0.05, -0.8, -0.6);
  sim::CoverageSettings settings;
  settings.cell_size = 1.0;
  settings.margin = 60.0;
  const sim::CoverageModel model =
      sim::CoverageModel::Build(target, testing::kPaperRegion, settings);

  std::vector<testing::Query> queries;
  const Eigen::Vector2d offsets[] = {{0.0, 0.0}, {1.2, -0.5}, {-0.8, 1.5}};
  for (double t : {2.0, 6.0, 10.0, 13.0, 18.0}) {
    const testing::Moments m = testing::AnalyticMoments(target, t);
    const Eigen::Matrix2d l = Eigen::Matrix2d(m.cov.llt().matrixL());
    for (const Eigen::Vector2d& o : offsets) queries.push_back({t, m.mean + l * o, 5.0});
  }
  const std::vector<testing::SampledP> sampled =
      testing::SampleDetection(target, queries, testing::FullOrSlice(400000, 100000), 20240917);
  std::vector<double> times;
  for (const testing::Query& q : queries) times.push_back(q.t);
  const sim::FastCoverage fast(model, times);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const testing::Query& query = queries[q];
    Eigen::Vector2d grad;
    const double exact = model.ExactPd(query.t, query.s, query.r, &grad);
    const double quick = fast.Pd(static_cast<int>(q), query.s, query.r);
    const double tol = std::max(3.0 * sampled[q].se, 0.01 * sampled[q].p);
    INFO("t = " << query.t << ", s = (" << query.s.x() << ", " << query.s.y() << "): sampled "
                << sampled[q].p << " +- " << sampled[q].se << ", exact " << exact << ", fast "
                << quick);
    CHECK(grad.allFinite());
    CHECK(std::abs(exact - sampled[q].p) <= tol);
    CHECK(std::abs(quick - exact) <= 0.02 * exact);
    if (q % 3 == 0) CHECK(sampled[q].p > 0.02);  // the disk on the mean sees real mass
  }
}
