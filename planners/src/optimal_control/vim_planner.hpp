#pragma once
// `vim`: the paper's geometric-transversals optimal-control planner (section IV).
#include <optional>
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// `init_planners`: the planners whose flown controls may start it (its `init` choices);
// `separated`: a planner that keeps the FoVs apart, flown when neither its plan nor its start
// does.
PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners,
                             std::optional<PlannerEntry> separated = std::nullopt);

}  // namespace trackcover::planners
