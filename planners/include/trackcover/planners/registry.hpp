#pragma once
// Planner name -> factory. Filled by an explicit call (BuiltinPlanners), never by static
// initialisers, which a static library's linker may drop.
#include <memory>
#include <string>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/planner_entry.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

class PlannerRegistry {
 public:
  void Add(PlannerEntry entry);  // throws on a duplicate name
  const PlannerEntry* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  const std::vector<PlannerEntry>& Entries() const { return entries_; }
  // The context scenario's planner (name and params), validated; unknown name -> ScenarioError.
  std::unique_ptr<sim::Planner> Create(const PlanningContext& context) const;
  // Checks name, parameters and the entry's own check without building anything.
  ParamValues Validate(const sim::Scenario& scenario) const;

 private:
  std::vector<PlannerEntry> entries_;
};

// Every planner that ships with trackcover (builtin_planners.cpp).
PlannerRegistry BuiltinPlanners();

}  // namespace trackcover::planners
