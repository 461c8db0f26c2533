#pragma once
// The closed-loop evaluation of one (condition, planner): the planner reacts to what the sensors
// report, so the vehicles' motion depends on the target and each of the condition's M tracks is
// flown as its own mission, with that track alone in the world (docs/closed-loop-montecarlo.md).
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::eval {

// `scenario` is the label's (LabelScenario) for one condition. Track m is ConditionTrack(m), as
// the open loop measures it, so a planner that does not react gives the open loop's counts,
// track for track. Deterministic from the arguments; shares only the const context.
PlannerOutcome FlyClosedLoop(const planners::PlanningContext& context,
                             const planners::PlannerEntry& entry, const sim::Scenario& scenario,
                             int num_targets);

}  // namespace trackcover::eval
