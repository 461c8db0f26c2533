#pragma once
// `direct`: the paper's direct-method comparison, an NLP solved by Ipopt (direct_nlp.hpp).
#include "trackcover/planners/registry.hpp"

namespace trackcover::planners {

PlannerEntry DirectPlannerEntry();

}  // namespace trackcover::planners
