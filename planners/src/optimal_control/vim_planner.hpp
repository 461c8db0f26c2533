#pragma once
// `vim`: the paper's geometric-transversals optimal-control planner (section IV).
#include <optional>
#include <vector>

#include "optimal_control/belief_replan.hpp"
#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// How vim with these parameters re-plans in closed loop (its replan_* and predictive_cell
// parameters): what its factory hands the planner, for benchmarks too.
BeliefReplan VimBeliefReplan(const ParamValues& values);

// `init_planners`: the planners whose flown controls may start it (its `init` choices);
// `separated`: a planner that keeps the FoVs apart, flown when neither its plan nor its start
// does.
PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners,
                             std::optional<PlannerEntry> separated = std::nullopt);

}  // namespace trackcover::planners
