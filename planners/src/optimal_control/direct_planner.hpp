#pragma once
// `direct`: the paper's direct-method comparison, an NLP solved by Ipopt (direct_nlp.hpp).
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// `init_planners`: the planners whose flown controls may start it (its `init` choices).
PlannerEntry DirectPlannerEntry(std::vector<PlannerEntry> init_planners);

}  // namespace trackcover::planners
