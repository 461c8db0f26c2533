#pragma once
// The direct method as the paper names it (section IV, [21]): sequential quadratic programming,
// here NLopt's SLSQP (Kraft's dense SQP with a BFGS Hessian, a descendant of Powell's [21]).
// The NLP's variables are the controls, |u| <= 1 as bounds; the states are eliminated through the
// exact ZOH dynamics (single shooting), so Phi and its gradient are ControlProblem's (without
// the separation penalty); the separation pairs are explicit inequality constraints, generated
// as they activate (direct_rounds.hpp). Dense: O((n K)^2) memory and O((n K)^3) work per
// iteration, so for small sizes (the growth measurement of docs/benchmarks.md).
#include "optimal_control/direct_rounds.hpp"

namespace trackcover::planners {

DirectResult SolveDirectSlsqp(const ControlProblem& problem, const ControlPlan& initial,
                              const DirectSettings& settings);

}  // namespace trackcover::planners
