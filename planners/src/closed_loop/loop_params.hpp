#pragma once
// The parameters vim, greedy and potential share for the closed loop (docs/closed-loop.md):
// `loop` (open: the plan made at T0 from the prior, today's behaviour; closed: re-plan from the
// belief the world keeps from every sensor's report), `replan_period` and `replan_spacing`.
#include <string>
#include <vector>

#include "trackcover/planners/params.hpp"
#include "trackcover/planners/planner_entry.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// The closed loop's period when replan_period is left at 0: measured on paper_fig5
// (docs/closed-loop.md, "Defaults"), short enough that the sensors follow what the looks
// teach, long enough that re-planning costs a small share of the mission.
inline constexpr double kClosedLoopReplanPeriod = 2.5;  // s
// A new detection re-plans at once unless a re-plan ran less than this long before.
inline constexpr double kDefaultReplanSpacing = 1.0;  // s

struct LoopSettings {
  bool closed = false;
  double replan_period = 0.0;   // s; 0: never (open loop) or the closed-loop default
  double replan_spacing = 0.0;  // s between a re-plan and one a new detection asks for

  // The re-planning period this loop flies, in seconds (0: never).
  double Period() const;
  // Period() and replan_spacing in whole world steps (at least 1 when positive), at most one
  // past the horizon (a period longer than the mission never comes).
  int PeriodSteps(const sim::Scenario& scenario) const;
  int SpacingSteps(const sim::Scenario& scenario) const;
};

ParamDecl LoopParam();
// `closed_loop`: whether the planner declares `loop` too (its doc then says what 0 means
// there); vim and direct share the open-loop meaning.
ParamDecl ReplanPeriodParam(bool closed_loop);
ParamDecl ReplanSpacingParam();
// For the planners that re-plan only in closed loop (greedy, potential): declares loop,
// replan_period and replan_spacing in `entry`, and adds CheckLoopSettings to its check and its
// factory.
void DeclareClosedLoop(PlannerEntry& entry);

// Reads the parameters LoopParams() declares (`loop` absent: open loop).
LoopSettings ReadLoopSettings(const ParamValues& values);
// Refuses (sim::ScenarioError at the parameter's line) a replan_period or replan_spacing below
// the world's time step, and, when `open_loop_replans` is false, a re-planning parameter set
// for an open loop that would never use it.
void CheckLoopSettings(const sim::Scenario& scenario, const ParamValues& values,
                       bool open_loop_replans);
// Refuses (sim::ScenarioError at the parameter's line), for an open loop, any of `closed_only`
// (parameters a planner reads only in closed loop) set off its declared default.
void RefuseClosedLoopOnly(const sim::Scenario& scenario, const ParamValues& values,
                          const std::vector<ParamDecl>& closed_only);

}  // namespace trackcover::planners
