#pragma once
// A closed-loop re-plan of vim (docs/closed-loop.md): the optimal-control problem of the
// remaining horizon with P_d from the belief's predictive instead of the prior, solved from the
// current plan's tail.
#include "optimal_control/control_problem.hpp"
#include "optimal_control/plan_optimiser.hpp"
#include "optimal_control/search_start.hpp"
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
  // While no sensor has reported anything, the other start a re-plan may optimise from (empty:
  // the tail only).
  SearchStart search_start;
  // While no sensor has reported anything: the re-plan's plan is optimised again on the
  // predictive less what its looks see (a particle's mass after a look that holds it times
  // 1 - detection probability), and of the two the one whose looks see more first is flown
  // (the chance of a first detection in the window, which the expected detections overcount by
  // every look at mass already seen), unless it overlaps more.
  bool first_look = false;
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
  double max_violation = 0.0;      // of what is flown, m^2
  bool from_search_start = false;  // optimised from the search start, not the tail
  // With BeliefReplan::first_look: J on the predictive less what the plan's own earlier looks
  // (at the intervals' ends) see, of the plan the expected detections chose and of what is
  // flown; 0 when not rated. Its P_d is the coverage field's, whose deposit blurs each disk's
  // edge by about a cell: a look at a disk already seen is still rated as seeing part of it.
  double seen_first_start = 0.0;
  double seen_first = 0.0;
  bool from_first_look = false;  // the plan optimised on the discounted predictive is flown
};

// The re-plan at observation.step (planner interval `first`): PredictiveProblem, solved from
// `tail` (the current plan's intervals first .. plan_steps - 1) held as the problem holds its
// controls. Never flies what the predictive rates below that start: the start is kept then.
// With replan.horizon > 0 the problem covers the intervals that start within that many seconds
// (a receding horizon); the tail's later controls follow unchanged. With a search start, while
// no sensor has reported anything, the optimiser starts from whichever of the two starts the
// predictive rates higher; what it makes from the search start is flown only when it ranks above
// the tail (separation first, then J: plan_ranking.hpp), else the re-plan runs from the tail.
ReplannedTail ReplanTail(const sim::Scenario& scenario, const sim::Observation& observation,
                         const sim::GridGeometry& grid, int plan_steps, int first,
                         const BeliefReplan& replan, double alpha, const ControlPlan& tail);

}  // namespace trackcover::planners
