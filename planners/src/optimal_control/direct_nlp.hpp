#pragma once
// The direct method (the paper's comparison, [10], [21]): the same SNMP problem transcribed at
// the same K points into an NLP — states and controls as variables, exact ZOH dynamics as
// equality constraints, |u| <= 1 as bounds, the FoV-separation constraints as inequalities —
// solved by Ipopt with exact first derivatives from the coverage library (limited-memory
// quasi-Newton Hessian).
#include <vector>

#include "optimal_control/control_problem.hpp"

namespace trackcover::planners {

struct DirectSettings {
  int max_iterations = 500;
  double tolerance = 1e-6;
  int max_constraint_rounds = 6;  // constraint generation for the separation pairs
  double max_seconds = 1e6;       // budget over all rounds (Ipopt's max_cpu_time for each)
};

struct DirectResult {
  ControlPlan controls;
  int iterations = 0;
  bool converged = false;
  int separation_constraints = 0;         // pair-steps in the last NLP
  std::vector<double> objective_history;  // Phi after each NLP round
};

DirectResult SolveDirect(const ControlProblem& problem, const ControlPlan& initial,
                         const DirectSettings& settings);

}  // namespace trackcover::planners
