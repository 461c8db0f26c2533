#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "planner_test_support.hpp"
#include "potential/potential_planner.hpp"
#include "support/workload.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;
using planners::testing::Param;

namespace {

// Smallest hull-to-hull gap over every flown step and pair (negative: interpenetration).
double MinHullGap(const planners::FlownPlan& flown, const sim::Scenario& scenario) {
  double gap = 1e300;
  for (const auto& row : flown.positions) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      for (std::size_t l = i + 1; l < row.size(); ++l) {
        const double reach = scenario.sensors[i].hull_radius + scenario.sensors[l].hull_radius;
        gap = std::min(gap, (row[i] - row[l]).norm() - reach);
      }
    }
  }
  return gap;
}

}  // namespace

TEST_CASE("potential-field vehicles never come closer than their hull radii", "[potential]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  // The defaults, and an aggressive setting whose crowd chattered into contact before the
  // per-step approach limit (pd_gain 10, lookahead 8 s).
  const std::vector<std::vector<sim::PlannerParam>> settings = {
      {}, {Param("pd_gain", "10"), Param("lookahead", "8"), Param("goal_range", "0.5")}};
  for (const auto& params : settings) {
    for (const std::uint64_t seed :
         testing::FullOrSlice<std::vector<std::uint64_t>>({1, 2, 3}, {1})) {
      sim::Scenario condition = scenario;
      condition.seed = seed;
      auto planner = planners::testing::MakePlanner(context, "potential", params);
      const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
      INFO("seed " << seed << " params " << params.size());
      CHECK(MinHullGap(flown, condition) > 0.0);
      CHECK(flown.contact_events == 0);
      double largest = 0.0;
      for (const auto& step : flown.controls) {
        for (const auto& u : step) largest = std::max(largest, u.cwiseAbs().maxCoeff());
      }
      CHECK(largest <= 1.0);
    }
  }
}

TEST_CASE("potential-field vehicles with momentum keep their hulls apart too", "[potential]") {
  // Double integrators: the gaps are measured less the stopping distance (Ge & Cui's rho_m).
  const sim::Scenario scenario = planners::testing::ShippedScenario("double_integrator.yaml");
  const planners::PlanningContext context(scenario);
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    sim::Scenario condition = scenario;
    condition.seed = seed;
    auto planner = planners::testing::MakePlanner(context, "potential");
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
    INFO("seed " << seed);
    CHECK(MinHullGap(flown, condition) > 0.0);
    CHECK(flown.contact_events == 0);
  }
}

TEST_CASE("the potential planner is deterministic for a seed", "[potential][determinism]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  sim::Scenario condition = scenario;
  condition.seed = 7;
  auto first = planners::testing::MakePlanner(context, "potential");
  auto second = planners::testing::MakePlanner(context, "potential");
  const planners::FlownPlan a = planners::FlyPlan(context, *first, condition);
  const planners::FlownPlan b = planners::FlyPlan(context, *second, condition);
  CHECK(a.positions == b.positions);
  CHECK(a.objective == b.objective);
  // The same planner object set up again gives the same flight.
  const planners::FlownPlan c = planners::FlyPlan(context, *first, condition);
  CHECK(a.positions == c.positions);
}

TEST_CASE("the potential field follows the pdf and beats fixed grid sites", "[potential]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  for (const std::uint64_t seed : testing::FullOrSlice<std::vector<std::uint64_t>>({1, 2}, {1})) {
    sim::Scenario condition = scenario;
    condition.seed = seed;
    auto potential = planners::testing::MakePlanner(context, "potential");
    auto fixed = planners::testing::MakePlanner(context, "grid");
    const double j_potential = planners::FlyPlan(context, *potential, condition).objective;
    const double j_grid = planners::FlyPlan(context, *fixed, condition).objective;
    INFO("seed " << seed << ": potential " << j_potential << ", grid " << j_grid);
    CHECK(j_potential > 2.0 * j_grid);
  }
}

TEST_CASE("potential parameters are typed and range-checked", "[potential][registry]") {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::PlannerEntry* entry = registry.Find("potential");
  REQUIRE(entry != nullptr);
  const planners::ParamValues defaults = planners::ValidateParams("potential", entry->params, {});
  CHECK(defaults.Double("repulsion") == 1.0);  // c_r = 1, the paper's value
  CHECK(defaults.Choice("repulsion_gap") == "hull");
  CHECK_THROWS_AS(planners::ValidateParams("potential", entry->params, {Param("lookahead", "-1")}),
                  sim::ScenarioError);
  CHECK_THROWS_AS(
      planners::ValidateParams("potential", entry->params, {Param("repulsion_gap", "centre")}),
      sim::ScenarioError);
}

TEST_CASE("the FoV repulsion gap keeps FoV disks nearly apart", "[potential]") {
  const sim::Scenario scenario = planners::testing::ShippedScenario();
  const planners::PlanningContext context(scenario);
  sim::Scenario condition = scenario;
  condition.seed = 4;
  auto planner =
      planners::testing::MakePlanner(context, "potential", {Param("repulsion_gap", "fov")});
  const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
  // Uniform starts may overlap at first; once spread, centres stay near r_i + r_l = 10 m apart.
  double closest = 1e300;
  for (std::size_t k = flown.positions.size() / 2; k < flown.positions.size(); ++k) {
    const auto& row = flown.positions[k];
    for (std::size_t i = 0; i < row.size(); ++i) {
      for (std::size_t l = i + 1; l < row.size(); ++l) {
        closest = std::min(closest, (row[i] - row[l]).norm());
      }
    }
  }
  CHECK(closest > 9.0);
  CHECK(MinHullGap(flown, condition) > 0.0);
}
