#pragma once
// `vim`: the paper's geometric-transversals optimal-control planner (section IV).
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// `init_planners`: the planners whose flown controls may start it (its `init` choices).
PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners);

}  // namespace trackcover::planners
