#pragma once
// A closed-loop re-plan of vim (docs/closed-loop.md): the optimal-control problem of the
// remaining horizon with P_d from the belief's predictive instead of the prior, solved from the
// current plan's tail.
#include "optimal_control/control_problem.hpp"
#include "optimal_control/plan_optimiser.hpp"
#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// How a planner with loop=closed re-plans on the belief.
struct BeliefReplan {
  double cell = 0.0;        // m, the predictive's grid (PredictiveGrid: 0 chooses)
  int hold = 1;             // planner intervals per control of a re-plan
  double horizon = 0.0;     // s a re-plan optimises ahead (0: to Tf); the plan's rest is kept
  PlanOptimiser optimiser;  // the re-plans' optimiser
};

// The problem at observation.step, which starts planner interval `first` of `plan_steps` over
// the horizon: the remaining plan_steps - first intervals with each control held `hold` of them,
// P_d at the ends of those held intervals from the predictive on `grid` (one coverage field per
// distinct radius), separation at every world step. When hold does not divide what remains, the
// last control reaches past Tf and its P_d is Tf's (the plan flies only its part before Tf).
// The predictive's draws are seeded by the scenario's seed and the step (PredictiveSeed).
// With `window` > 0 only intervals first .. first + window - 1 (cut at Tf) are planned.
ControlProblem PredictiveProblem(const sim::Scenario& scenario, const sim::Observation& observation,
                                 const sim::GridGeometry& grid, int plan_steps, int first, int hold,
                                 double alpha, int window = 0);

struct ReplannedTail {
  ControlPlan controls;         // planner intervals first .. plan_steps - 1
  int window = 0;               // of which the first `window` were re-planned (the rest: tail's)
  OptimisedPlan optimised;      // the optimiser's account
  double start_coverage = 0.0;  // J of the start and of what is flown, on the predictive
  double coverage = 0.0;
  double max_violation = 0.0;  // of what is flown, m^2
};

// The re-plan at observation.step (planner interval `first`): PredictiveProblem, solved from
// `tail` (the current plan's intervals first .. plan_steps - 1) held as the problem holds its
// controls. Never flies what the predictive rates below that start: the start is kept then.
// With replan.horizon > 0 the problem covers the intervals that start within that many seconds
// (a receding horizon); the tail's later controls follow unchanged.
ReplannedTail ReplanTail(const sim::Scenario& scenario, const sim::Observation& observation,
                         const sim::GridGeometry& grid, int plan_steps, int first,
                         const BeliefReplan& replan, double alpha, const ControlPlan& tail);

}  // namespace trackcover::planners
