#pragma once
// The closed-loop evaluation of one (condition, planner): the planner reacts to what the sensors
// report, so the vehicles' motion depends on the targets and each of the condition's M target
// sets is flown as its own mission, with that set in the world (docs/closed-loop-montecarlo.md).
#include <cstdint>

#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::eval {

// The seed of mission m's world (its detection draws and beliefs): the first draw of
// MakeStream(condition_seed, kStreamMission, m), so the missions' sensor noise is independent.
std::uint64_t MissionSeed(std::uint64_t condition_seed, int mission);

// `scenario` is the label's (LabelScenario) for one condition, with its T = NumTargets()
// targets. Mission m holds tracks m T .. m T + T - 1 (ConditionTrack), those the open loop
// measures, so a planner that does not react gives the open loop's counts track for track; the
// reports are the world's (DetectionRecord in track order). The world keeps beliefs when the
// planner uses them. Deterministic from the arguments; shares only the const context.
PlannerOutcome FlyClosedLoop(const planners::PlanningContext& context,
                             const planners::PlannerEntry& entry, const sim::Scenario& scenario,
                             int num_missions);

}  // namespace trackcover::eval
