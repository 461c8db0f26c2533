#pragma once
// `vim`: the paper's geometric-transversals optimal-control planner (section IV).
#include "trackcover/planners/registry.hpp"

namespace trackcover::planners {

PlannerEntry VimPlannerEntry();

}  // namespace trackcover::planners
