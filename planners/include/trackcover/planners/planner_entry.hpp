#pragma once
// What a planner family hands the registry: its name, its typed parameters and a factory.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// The context outlives the planner; planners take their shared belief from it.
using PlannerFactory =
    std::function<std::unique_ptr<sim::Planner>(const PlanningContext&, const ParamValues&)>;

// The per-scenario tables a planner asks its context for (context.hpp), known from the
// scenario and parameters alone, so that their memory is checked before any work
// (preflight.hpp).
struct PrecomputationNeeds {
  std::vector<int> marginal_steps;  // UniformTimeCoverage(steps); the world's K: WorldStepCoverage
  std::vector<int> field_steps;     // CoverageField(steps, r) for every sensor's radius r
};

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::vector<ParamDecl> params;
  PlannerFactory make;
  // Optional: checks of the whole scenario (problem sizes) that Validate runs after the
  // parameters, before anything is built; throws ScenarioError. Every refusal `make` can
  // give must be here, so that `validate` gives it too.
  std::function<void(const sim::Scenario&, const ParamValues&)> check;
  // Optional: what `make` and the planner precompute through the context (none when unset).
  std::function<PrecomputationNeeds(const sim::Scenario&, const ParamValues&)> needs;
};

}  // namespace trackcover::planners
