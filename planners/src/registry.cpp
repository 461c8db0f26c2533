#include "trackcover/planners/registry.hpp"

#include <stdexcept>

namespace trackcover::planners {

void PlannerRegistry::Add(PlannerEntry entry) {
  if (Find(entry.name) != nullptr) {
    throw std::logic_error("planner registered twice: " + entry.name);
  }
  entries_.push_back(std::move(entry));
}

const PlannerEntry* PlannerRegistry::Find(const std::string& name) const {
  for (const PlannerEntry& entry : entries_) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::vector<std::string> PlannerRegistry::Names() const {
  std::vector<std::string> names;
  for (const PlannerEntry& entry : entries_) names.push_back(entry.name);
  return names;
}

ParamValues PlannerRegistry::Validate(const sim::Scenario& scenario) const {
  const PlannerEntry* entry = Find(scenario.planner.name);
  if (entry == nullptr) {
    std::string known;
    for (const std::string& name : Names()) known += (known.empty() ? "" : ", ") + name;
    throw sim::ScenarioError(
        scenario.planner.where, "planner.name",
        "unknown planner '" + scenario.planner.name + "'; expected one of: " + known);
  }
  ParamValues values = ValidateParams(entry->name, entry->params, scenario.planner.params);
  if (entry->check) entry->check(scenario, values);
  return values;
}

std::unique_ptr<sim::Planner> PlannerRegistry::Create(const PlanningContext& context) const {
  const ParamValues values = Validate(context.scenario());
  return Find(context.scenario().planner.name)->make(context, values);
}

}  // namespace trackcover::planners
