#pragma once
// Every planner's objective computed the same way: plan, fly the plan in the world from the
// initial positions (contacts and all), then J of the flown trajectories at the world's steps.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

struct FlownPlan {
  std::vector<double> times;                            // t_0 .. t_K
  std::vector<std::vector<Eigen::Vector2d>> positions;  // [k][i], k = 0..K
  std::vector<std::vector<Eigen::Vector2d>> controls;   // [k][i], k = 0..K-1
  std::vector<double> pd_sum;             // sum_i P_d(i, t_k) for k = 1..K (index k - 1), eq. 14-15
  double objective = 0.0;                 // J: the mean of pd_sum, the time-average over (T0, Tf]
  double max_separation_violation = 0.0;  // max over k, i < l of (r_i + r_l)^2 - d_il^2, >= 0
  // The same over the pairs that start apart, and over the others from the step they first
  // part on: what is left once the start's overlaps have cleared (0 for a plan that parts such
  // pairs and keeps every FoV apart after). A pair that never parts is counted in
  // pairs_never_apart instead.
  double separation_violation_once_apart = 0.0;
  int pairs_never_apart = 0;
  int contact_events = 0;
  sim::PlanReport report;     // the planner's own account
  double plan_seconds = 0.0;  // Setup time: the planner's own planning
  double fly_seconds = 0.0;
};

// Sets up `planner` for `condition` (the context's scenario with this condition's seed and
// starts) and flies it with no target: the open-loop evaluation. Planners with loop=open
// (every planner by default, and grid, random and direct always) ignore what the sensors see,
// so their motion does not depend on the target and this flight is theirs for every track.
// vim, greedy and potential with loop=closed react to the looks (docs/closed-loop.md): here
// they fly the mission in which no look ever sees a target (the world keeps the scenario's
// targets' beliefs, UsesBelief); with a target their flight differs by track (sim::RunMission).
// J uses context.WorldStepCoverage().
FlownPlan FlyPlan(const PlanningContext& context, sim::Planner& planner,
                  const sim::Scenario& condition);

// max over pairs of (r_i + r_l)^2 - ||s_i - s_l||^2 clipped at 0, by a sweep over x.
double MaxSeparationViolation(const std::vector<Eigen::Vector2d>& positions,
                              const std::vector<double>& radii);

struct SeparationOnceApart {
  double violation = 0.0;  // FlownPlan::separation_violation_once_apart
  int pairs_never_apart = 0;
};
// Over positions[0..] (row 0 the start): the largest violation of pairs apart at the start,
// and of the others after the row where they first reach r_i + r_l.
SeparationOnceApart SeparationViolationOnceApart(
    const std::vector<std::vector<Eigen::Vector2d>>& positions, const std::vector<double>& radii);

}  // namespace trackcover::planners
