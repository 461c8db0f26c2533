#pragma once
// vim's closed-loop search start (docs/closed-loop.md, "What a re-plan does"): while no sensor has
// reported anything, a re-plan also starts from the vehicles driven to greedy's sites placed on
// the re-plan's own predictive. The current plan's tail is a local start: the objective's
// gradient is zero for a sensor whose FoV holds none of the belief, so from the tail alone such a
// sensor stays idle however much of the belief has moved elsewhere; greedy's placement is global.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>

#include "optimal_control/control_problem.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// Controls for a re-plan's `intervals` held intervals from the vehicles' `states`, given the
// predictive the re-plan's P_d comes from, whose time j is the end of interval j and stands for
// its `steps_per_interval` world steps.
using SearchStart = std::function<ControlPlan(
    const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states,
    const sim::FastCoverage& predictive, int steps_per_interval, int intervals)>;

// Greedy's placement at its defaults (value arrival; candidates kGreedyReplanSpacing times
// sparser than Setup's, as greedy's own re-plans) on the predictive, from `context`'s shared
// greedy tables (built there once, as for vim's greedy start), each vehicle driven to the site
// placed for it by the sites' saturated LQR (site_tracking.hpp), its controls averaged over each
// interval.
SearchStart GreedySearchStart(const PlanningContext& context);

}  // namespace trackcover::planners
