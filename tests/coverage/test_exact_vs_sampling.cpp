// P_d of eq. 14 against sampled tracks of the paper's Table I model (paper_fig5.yaml): the
// exact cone integral within max(3 standard errors, 1%) of 10^6 tracks, the fast path within
// 2% of the exact one, at points over all five intervals.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cstdio>

#include "coverage_support.hpp"
#include "support/workload.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

namespace {

// Offsets in units of the marginal's Cholesky factor, cycled with the radii below, so points
// sit at the centre, on the flanks and in the tails of f_X(t).
const Eigen::Vector2d kOffsets[] = {{0.0, 0.0}, {0.8, -0.4},  {-1.5, 1.0},
                                    {2.5, 0.5}, {-0.3, -2.2}, {1.8, -1.2}};
const double kRadii[] = {5.0, 15.0, 5.0, 40.0, 15.0, 5.0};

std::vector<testing::Query> PaperQueries(const sim::TargetModel& model) {
  const double times[] = {0.0,  0.05, 1.5,  4.0,  7.5,  10.0, 12.0, 16.0, 20.0, 21.0,
                          25.0, 29.0, 30.5, 34.0, 38.0, 40.0, 41.0, 45.0, 50.0};
  std::vector<testing::Query> out;
  int k = 0;
  for (double t : times) {
    const testing::Moments m = testing::AnalyticMoments(model, t);
    const Eigen::Matrix2d l = Eigen::Matrix2d(m.cov.llt().matrixL());
    for (int rep = 0; rep < 2; ++rep, ++k) {
      const int c = k % 6;
      out.push_back({t, m.mean + l * kOffsets[c], kRadii[c]});
    }
  }
  // Right at the start: the disk on the Gaussian's mean (the origin-inside case) and beside it.
  out.push_back({0.02, model.initial_mean, 5.0});
  out.push_back({0.02, model.initial_mean + Eigen::Vector2d(7.0, 0.0), 5.0});
  return out;
}

}  // namespace

TEST_CASE("exact P_d matches 10^6 sampled tracks of the paper's model, fast path within 2%",
          "[coverage][sampling]") {
  const sim::Scenario scenario = testing::PaperFig5Scenario();
  const sim::CoverageModel model = sim::CoverageModel::Build(scenario);
  const std::vector<testing::Query> queries = PaperQueries(scenario.targets[0].model);
  const std::vector<testing::SampledP> sampled = testing::SampleDetection(
      scenario.targets[0].model, queries, testing::FullOrSlice(1000000, 200000), 20240601);

  std::vector<double> times;
  for (const auto& q : queries) times.push_back(q.t);
  const sim::FastCoverage fast(model, times);

  int small = 0;
  int large = 0;
  std::vector<int> per_interval(scenario.targets[0].model.intervals.size(), 0);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const testing::Query& query = queries[q];
    const double exact = model.ExactPd(query.t, query.s, query.r);
    const double quick = fast.Pd(static_cast<int>(q), query.s, query.r);
    const double tol = std::max(3.0 * sampled[q].se, 0.01 * sampled[q].p);
    INFO("t = " << query.t << ", s = (" << query.s.x() << ", " << query.s.y()
                << "), r = " << query.r << ": sampled " << sampled[q].p << " +- " << sampled[q].se
                << ", exact " << exact << ", fast " << quick);
    CHECK(std::abs(exact - sampled[q].p) <= tol);
    CHECK(std::abs(quick - exact) <= 0.02 * exact);
    small += sampled[q].p < 0.01 ? 1 : 0;
    large += sampled[q].p > 0.5 ? 1 : 0;
    ++per_interval[scenario.targets[0].model.IntervalAt(query.t)];
  }
  // The spread the check is meant to have: tails and cores, every interval.
  CHECK(queries.size() >= 30);
  CHECK(small >= 3);
  CHECK(large >= 3);
  for (int count : per_interval) CHECK(count >= 5);
}
