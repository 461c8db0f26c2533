#pragma once
// The direct method (the paper's comparison, [10], [21]): the same SNMP problem transcribed at
// the same K points into an NLP — states and controls as variables, exact ZOH dynamics as
// equality constraints, |u| <= 1 as bounds, the FoV-separation constraints as inequalities —
// solved by Ipopt with exact first derivatives from the coverage library (limited-memory
// quasi-Newton Hessian), by constraint generation (direct_rounds.hpp).
#include "optimal_control/direct_rounds.hpp"

namespace trackcover::planners {

DirectResult SolveDirect(const ControlProblem& problem, const ControlPlan& initial,
                         const DirectSettings& settings);

}  // namespace trackcover::planners
