#pragma once
// Shared by the planner tests: the paper scenarios, planner parameters and registry look-ups.
#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::planners::testing {

// A shipped scenario file (scenarios/), paper_fig5 unless told.
inline sim::Scenario ShippedScenario(const std::string& file = "paper_fig5.yaml") {
  return sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/" + file);
}

inline sim::PlannerParam Param(std::string key, std::string value) {
  return {std::move(key), std::move(value), {"test", 0, 0}};
}

// A registered planner with its parameters validated as a scenario's would be.
inline std::unique_ptr<sim::Planner> MakePlanner(
    const PlanningContext& context, const std::string& name,
    const std::vector<sim::PlannerParam>& params = {}) {
  const PlannerRegistry registry = BuiltinPlanners();
  const PlannerEntry* entry = registry.Find(name);
  REQUIRE(entry != nullptr);
  return entry->make(context, ValidateParams(name, entry->params, params));
}

}  // namespace trackcover::planners::testing
