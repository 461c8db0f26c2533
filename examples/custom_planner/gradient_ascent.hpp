#pragma once
// A planner written outside the trackcover tree: each sensor climbs the gradient of its own
// detection probability P_d a few seconds ahead, read from the planning context's shared
// coverage tables. Registered by main.cpp beside the shipped planners.
#include "trackcover/planners/planner_entry.hpp"

namespace custom {

// `gradient_ascent`, with typed parameters `lookahead` (s) and `gain`.
trackcover::planners::PlannerEntry GradientAscentEntry();

}  // namespace custom
