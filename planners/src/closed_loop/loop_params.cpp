#include "closed_loop/loop_params.hpp"

#include <algorithm>
#include <cmath>

namespace trackcover::planners {
double LoopSettings::Period() const {
  if (replan_period > 0.0) return replan_period;
  return closed ? kClosedLoopReplanPeriod : 0.0;
}

namespace {

int WorldSteps(double seconds, const sim::Scenario& scenario) {
  if (!(seconds > 0.0)) return 0;
  const double steps = std::max(1.0, std::round(seconds / scenario.time_step));
  return static_cast<int>(std::min(steps, scenario.NumSteps() + 1.0));
}

}  // namespace

int LoopSettings::PeriodSteps(const sim::Scenario& scenario) const {
  return WorldSteps(Period(), scenario);
}

int LoopSettings::SpacingSteps(const sim::Scenario& scenario) const {
  return WorldSteps(replan_spacing, scenario);
}

ParamDecl LoopParam() {
  return {"loop",
          ParamType::kChoice,
          "open",
          std::nullopt,
          std::nullopt,
          {"open", "closed"},
          "open: fly the plan made at T0 from the prior, whatever the sensors see; closed: "
          "re-plan every replan_period and at each new detection from the belief the world "
          "keeps from every sensor's report (docs/closed-loop.md)"};
}

ParamDecl ReplanPeriodParam(bool closed_loop) {
  std::string doc =
      closed_loop
          ? "s: re-plan the remaining horizon every this many seconds; 0: never in open loop "
            "(vim: from the prior), every " +
                ShortestText(kClosedLoopReplanPeriod) +
                " s in closed loop (from the belief's predictive); at least the world's time step"
          : "s: receding horizon, re-plan the remaining horizon from the observed states every "
            "this many seconds (0: never); at least the world's time step";
  return {"replan_period", ParamType::kDouble, "0", 0.0, 1e9, {}, std::move(doc)};
}

ParamDecl ReplanSpacingParam() {
  return {"replan_spacing",
          ParamType::kDouble,
          ShortestText(kDefaultReplanSpacing),
          0.0,
          1e9,
          {},
          "s, closed loop: a new detection (a report after a step with none) re-plans at once "
          "unless a re-plan ran less than this long before, and then as soon as this has passed "
          "(a target that flickers at a FoV's edge does not re-plan every step)"};
}

void DeclareClosedLoop(PlannerEntry& entry) {
  entry.params.push_back(LoopParam());
  entry.params.push_back(ReplanPeriodParam(true));
  entry.params.push_back(ReplanSpacingParam());
  entry.check = [check = std::move(entry.check)](const sim::Scenario& scenario,
                                                 const ParamValues& values) {
    if (check) check(scenario, values);
    CheckLoopSettings(scenario, values, /*open_loop_replans=*/false);
  };
  entry.make = [make = std::move(entry.make)](const PlanningContext& context,
                                              const ParamValues& values) {
    CheckLoopSettings(context.scenario(), values, /*open_loop_replans=*/false);
    return make(context, values);
  };
}

LoopSettings ReadLoopSettings(const ParamValues& values) {
  LoopSettings settings;
  const auto& all = values.All();
  if (all.count("loop") != 0) settings.closed = values.Choice("loop") == "closed";
  if (all.count("replan_period") != 0) settings.replan_period = values.Double("replan_period");
  if (all.count("replan_spacing") != 0) settings.replan_spacing = values.Double("replan_spacing");
  return settings;
}

namespace {

[[noreturn]] void RefuseSetForOpenLoop(const sim::Scenario& scenario, const std::string& name) {
  throw sim::ScenarioError(ParamLocation(scenario, name), "planner.params." + name,
                           name +
                               " applies to loop=closed only, and this planner flies loop=open; "
                               "set loop: closed, or leave " +
                               name + " out");
}

// Moved off its default for an open loop that would never read it: say so, not ignore it.
// (By value, not by the scenario's keys: a baseline made inside vim sees vim's keys.)
void RefuseForOpenLoop(const sim::Scenario& scenario, const ParamValues& values,
                       const std::string& name, double default_value) {
  if (values.All().count(name) == 0 || values.Double(name) == default_value) return;
  RefuseSetForOpenLoop(scenario, name);
}

}  // namespace

void RefuseClosedLoopOnly(const sim::Scenario& scenario, const ParamValues& values,
                          const std::vector<ParamDecl>& closed_only) {
  if (ReadLoopSettings(values).closed) return;
  for (const ParamDecl& decl : closed_only) {
    if (decl.type == ParamType::kDouble || decl.type == ParamType::kInt) {
      RefuseForOpenLoop(scenario, values, decl.name, std::stod(decl.default_value));
      continue;
    }
    if (values.All().count(decl.name) == 0) continue;
    const bool at_default = decl.type == ParamType::kBool
                                ? values.Bool(decl.name) == (decl.default_value == "true")
                                : values.Choice(decl.name) == decl.default_value;
    if (!at_default) RefuseSetForOpenLoop(scenario, decl.name);
  }
}

void CheckLoopSettings(const sim::Scenario& scenario, const ParamValues& values,
                       bool open_loop_replans) {
  const LoopSettings settings = ReadLoopSettings(values);
  const auto refuse = [&](const std::string& name, const std::string& message) {
    throw sim::ScenarioError(ParamLocation(scenario, name), "planner.params." + name, message);
  };
  const auto at_least_a_step = [&](const std::string& name, double seconds) {
    if (seconds > 0.0 && seconds < scenario.time_step) {
      refuse(name, name + " = " + ShortestText(seconds) + " s is below the world's time step " +
                       ShortestText(scenario.time_step) +
                       " s; expected 0 or at least one time step");
    }
  };
  at_least_a_step("replan_period", settings.replan_period);
  at_least_a_step("replan_spacing", settings.replan_spacing);
  if (settings.closed) return;
  RefuseForOpenLoop(scenario, values, "replan_spacing", kDefaultReplanSpacing);
  if (!open_loop_replans) RefuseForOpenLoop(scenario, values, "replan_period", 0.0);
}

}  // namespace trackcover::planners
