#pragma once
// What the optimal-control planners hand their optimiser (vim's or direct's) and get back.
#include <functional>
#include <string>
#include <vector>

#include "optimal_control/control_problem.hpp"
#include "optimal_control/first_order_optimality.hpp"

namespace trackcover::planners {

struct OptimisedPlan {
  ControlPlan controls;
  int iterations = 0;
  bool converged = false;
  std::string solver_status;  // sim::PlanReport::solver_status
  std::vector<double> objective_history;
  std::vector<double> coverage_history;  // the three below may be empty
  std::vector<double> violation_history;
  std::vector<double> control_change_history;
  // The first-order test at `controls` (first_order_optimality.hpp); converged above is its
  // outcome, and `multipliers` says which multipliers the Lagrangian's gradient used.
  FirstOrderOptimality optimality;
  OptimalityTolerances tolerances;
  std::string multipliers;
  std::vector<double> stationarity_history;  // relative, per accepted iteration (may be empty)
};

// Solves the problem from an initial guess.
using PlanOptimiser = std::function<OptimisedPlan(const ControlProblem&, ControlPlan initial)>;

}  // namespace trackcover::planners
