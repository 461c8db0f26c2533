#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "greedy/arrival_table.hpp"
#include "greedy/greedy_planner.hpp"
#include "planner_test_support.hpp"
#include "support/workload.hpp"
#include "trackcover/planners/evaluation.hpp"

using namespace trackcover;

namespace {

std::vector<Eigen::Vector2d> Starts(const sim::Scenario& scenario) {
  return sim::InitialPositions(scenario, scenario.seed);
}

}  // namespace

TEST_CASE("arrival times match the single integrator's full-speed travel", "[greedy]") {
  const double dt = 0.1;
  const auto dynamics = sim::Discretize(sim::VehicleDynamics::SingleIntegrator(10.0), dt);
  const planners::ArrivalTable table(dynamics, 1e-3, {100.0, 60.0}, 10.0, 1.0, 500);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(50.0, 0.0),
                                   Eigen::Vector2d(-30.0, 60.0), Eigen::Vector2d(100.0, -20.0)}) {
    // Full speed per axis (1 m per step), stopping within 1 m: about max(|dx|, |dy|) - 1 steps.
    const double expected = std::max(0.0, d.cwiseAbs().maxCoeff() - 1.0);
    CHECK(table.Steps(d) == Approx(expected).margin(1.0));
  }
}

TEST_CASE("greedy sites keep the FoV separation and the communication range", "[greedy]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  planners::GreedyOptions options;
  options.comm_range = 25.0;
  const planners::GreedyPrecomputation greedy(context.WorldStepCoverage(), scenario, options);
  const planners::GreedyPlacement placement = greedy.Place(scenario, Starts(scenario));
  REQUIRE(static_cast<int>(placement.sites.size()) == scenario.NumSensors());
  std::vector<int> vehicles = placement.vehicles;
  std::sort(vehicles.begin(), vehicles.end());
  for (int i = 0; i < scenario.NumSensors(); ++i) CHECK(vehicles[i] == i);  // one site each
  for (std::size_t j = 0; j < placement.sites.size(); ++j) {
    CHECK(scenario.region.Contains(placement.sites[j]));
    double nearest = 1e300;
    for (std::size_t l = 0; l < j; ++l) {
      const double d = (placement.sites[j] - placement.sites[l]).norm();
      CHECK(d >= 10.0 - 1e-12);  // r_i + r_l
      nearest = std::min(nearest, d);
    }
    if (j > 0) CHECK(nearest <= 25.0);
  }
}

TEST_CASE("the greedy objective is J of its sites held fixed over the horizon", "[greedy]") {
  // The paper's variant: sites worth their coverage over all of (T0, Tf], independent of starts.
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  planners::GreedyOptions options;
  options.value = planners::GreedyValue::kHorizon;
  const planners::GreedyPrecomputation greedy(context.WorldStepCoverage(), scenario, options);
  const planners::GreedyPlacement placement = greedy.Place(scenario, Starts(scenario));
  sim::Scenario other = scenario;
  other.seed = 99;
  CHECK(greedy.Place(other, Starts(other)).sites == placement.sites);

  const sim::FastCoverage& coverage = context.WorldStepCoverage();
  const std::vector<double> radii(scenario.NumSensors(), 5.0);
  for (std::size_t m = 1; m <= placement.sites.size(); ++m) {
    const std::vector<Eigen::Vector2d> first(placement.sites.begin(), placement.sites.begin() + m);
    const sim::NetworkPositions held(coverage.NumTimes(), first);
    const std::vector<double> r(radii.begin(), radii.begin() + m);
    CHECK(coverage.Objective(held, r) == Approx(placement.objective[m - 1]).epsilon(1e-9));
  }
  // The accepted first site is a local optimum of the compass search (down to 0.1 m).
  const Eigen::Vector2d site = placement.sites[0];
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-1.0, 0.0),
                                   Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, -1.0)}) {
    const sim::NetworkPositions moved(coverage.NumTimes(), {site + d});
    CHECK(coverage.Objective(moved, {5.0}) <= placement.objective[0]);
  }
}

TEST_CASE("the greedy placement's J is monotone in the number of sites", "[greedy]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  auto planner = planners::testing::MakePlanner(context, "greedy");
  double previous = 0.0;
  for (const int n : testing::FullOrSlice<std::vector<int>>({5, 10, 15, 20}, {5, 10})) {
    sim::Scenario condition = scenario;
    condition.sensors.resize(n);
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
    const std::vector<double>& history = flown.report.objective_history;
    REQUIRE(static_cast<int>(history.size()) == n);
    CHECK(std::is_sorted(history.begin(), history.end()));
    INFO("n = " << n << ": J " << flown.objective);
    CHECK(flown.objective > previous);
    previous = flown.objective;
  }
}

TEST_CASE("greedy beats random sites on the paper scenario for every seed tried", "[greedy]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  auto greedy = planners::testing::MakePlanner(context, "greedy");
  auto horizon = planners::testing::MakePlanner(context, "greedy",
                                                {planners::testing::Param("value", "horizon")});
  for (const std::uint64_t seed :
       testing::FullOrSlice<std::vector<std::uint64_t>>({1, 2, 3, 4, 5}, {1})) {
    sim::Scenario condition = scenario;
    condition.seed = seed;
    auto random = planners::testing::MakePlanner(context, "random");
    const double j_greedy = planners::FlyPlan(context, *greedy, condition).objective;
    const double j_horizon = planners::FlyPlan(context, *horizon, condition).objective;
    const double j_random = planners::FlyPlan(context, *random, condition).objective;
    INFO("seed " << seed << ": greedy " << j_greedy << ", horizon " << j_horizon << ", random "
                 << j_random);
    CHECK(j_greedy > j_random);
    CHECK(j_horizon > j_random);
    CHECK(j_greedy > j_horizon);  // counting coverage only after arrival pays
  }
}

TEST_CASE("the greedy planner is deterministic for a seed", "[greedy][determinism]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  sim::Scenario condition = scenario;
  condition.seed = 11;
  planners::GreedyOptions one_thread;
  planners::GreedyOptions two_threads;
  two_threads.threads = 2;
  planners::GreedyPlanner first(context, one_thread);
  planners::GreedyPlanner second(context, two_threads);
  const planners::FlownPlan a = planners::FlyPlan(context, first, condition);
  const planners::FlownPlan b = planners::FlyPlan(context, second, condition);
  CHECK(first.Placement().sites == second.Placement().sites);
  CHECK(a.positions == b.positions);
  CHECK(a.objective == b.objective);
  CHECK(a.report.max_constraint_violation == 0.0);
}

TEST_CASE("greedy's transits keep the FoVs apart, where straight drives cross", "[greedy]") {
  // Twenty vehicles from uniform starts converge on the target's lane: driven straight, some
  // pass through one another; kept apart, no pair once apart comes closer than r_i + r_l again.
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  for (const std::uint64_t seed : {1, 2}) {
    sim::Scenario condition = scenario;
    condition.seed = seed;
    planners::GreedyPlanner separated(context, planners::GreedyOptions{},
                                      planners::GreedyPlanner::Transit::kSeparated);
    planners::GreedyPlanner direct(context, planners::GreedyOptions{},
                                   planners::GreedyPlanner::Transit::kDirect);
    const planners::FlownPlan kept = planners::FlyPlan(context, separated, condition);
    const planners::FlownPlan crossing = planners::FlyPlan(context, direct, condition);
    INFO("seed " << seed << ": direct " << crossing.separation_violation_once_apart
                 << " m^2, separated " << kept.separation_violation_once_apart << " m^2");
    CHECK(separated.Placement().sites == direct.Placement().sites);
    CHECK(crossing.separation_violation_once_apart > 10.0);
    CHECK(kept.separation_violation_once_apart == 0.0);
    CHECK(kept.pairs_never_apart == 0);
    CHECK(kept.contact_events == 0);
  }
}
