#pragma once
// plan.json: what one planner planned and flew (planners::FlyPlan), for `trackcover plan` and
// the Python package's tc.plan().
#include <string>

#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::eval {

// J of the flown trajectories, the planner's own report (iterations, convergence, its imposed
// violation and histories) and the flown separation; the *_seconds values are wall-clock.
std::string PlanJson(const sim::Scenario& scenario, const planners::FlownPlan& flown,
                     double precompute_seconds, double total_seconds);

}  // namespace trackcover::eval
