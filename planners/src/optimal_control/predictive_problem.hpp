#pragma once
// A closed-loop re-plan of vim (docs/closed-loop.md): the optimal-control problem of the
// remaining horizon with P_d from the belief's predictive instead of the prior.
#include "optimal_control/control_problem.hpp"
#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// The problem at observation.step, which starts planner interval `first` of `plan_steps` over
// the horizon: the remaining plan_steps - first intervals with each control held `hold` of them,
// P_d at the ends of those held intervals from the predictive on `grid` (one coverage field per
// distinct radius), separation at every world step. When hold does not divide what remains, the
// last control reaches past Tf and its P_d is Tf's (the plan flies only its part before Tf).
// The predictive's draws are seeded by the scenario's seed and the step (PredictiveSeed).
ControlProblem PredictiveProblem(const sim::Scenario& scenario, const sim::Observation& observation,
                                 const sim::GridGeometry& grid, int plan_steps, int first,
                                 int hold, double alpha);

}  // namespace trackcover::planners
