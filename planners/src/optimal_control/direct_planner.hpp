#pragma once
// `direct`: the paper's direct-method comparison, an NLP solved by Ipopt (direct_nlp.hpp).
#include <optional>
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// `init_planners`: the planners whose flown controls may start it (its `init` choices);
// `separated`: a planner that keeps the FoVs apart, flown when neither its plan nor its start
// does.
PlannerEntry DirectPlannerEntry(std::vector<PlannerEntry> init_planners,
                                std::optional<PlannerEntry> separated = std::nullopt);

}  // namespace trackcover::planners
