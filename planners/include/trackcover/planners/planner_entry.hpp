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

struct PlannerEntry {
  std::string name;
  std::string summary;
  std::vector<ParamDecl> params;
  PlannerFactory make;
  // Optional: checks of the whole scenario (problem sizes) that Validate runs after the
  // parameters, before anything is built; throws ScenarioError.
  std::function<void(const sim::Scenario&, const ParamValues&)> check;
};

}  // namespace trackcover::planners
