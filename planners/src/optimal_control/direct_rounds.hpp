#pragma once
// What the direct methods (Ipopt on the full transcription, direct_nlp.hpp; SLSQP on the
// controls, slsqp_direct.hpp) share: their settings and result, the separation pairs made
// explicit constraints, and the constraint generation that adds them as they activate.
#include <functional>
#include <string>
#include <vector>

#include "optimal_control/control_problem.hpp"

namespace trackcover::planners {

struct DirectSettings {
  int max_iterations = 500;  // per constraint-generation round (SLSQP: evaluations)
  double tolerance = 1e-6;
  int max_constraint_rounds = 6;  // constraint generation for the separation pairs
  // Budget over all rounds, s: each round gets what is left (Ipopt's max_cpu_time, CPU time;
  // NLopt's maxtime, wall time), checked between rounds in wall time.
  double max_seconds = 60.0;
};

struct DirectResult {
  ControlPlan controls;
  int iterations = 0;
  // The last round's solver met its own tolerance and its solution keeps the separation (the
  // largest violation at most 1e-3 m^2, as VIM counts it).
  bool converged = false;
  std::string status;                     // the last round's solver result, by name
  int separation_constraints = 0;         // pair-steps in the last NLP
  std::vector<double> objective_history;  // Phi after each NLP round
};

// One pair of vehicles at one separation time whose distance is an explicit constraint.
struct PairStep {
  int k;  // control interval: from t_k to t_{k+1}
  int j;  // separation time (j + 1) / h into it; j = h - 1 is t_{k+1}
  int i;
  int l;
  bool operator<(const PairStep& o) const;
};

// One NLP solved from `guess` with the separation constraints of `pairs`, in at most `seconds`,
// its objective Phi (without penalty) multiplied by `objective_scale`.
struct DirectRound {
  ControlPlan controls;  // empty: the solver returned no point
  int iterations = 0;
  bool solved = false;  // met its own tolerance
  std::string status;
};
using DirectRoundSolver =
    std::function<DirectRound(const ControlPlan& guess, const std::vector<PairStep>& pairs,
                              double seconds, double objective_scale)>;

// Constraint generation: the pairs that come within 2 m of touching in the guess, then every
// pair the solution violates, re-solving from it, until none is violated, the rounds run out
// or the budget is spent. P_d gradients are ~1e-4, so the objective is scaled for the solver
// to make its largest gradient at the guess ~1 (unscaled, Ipopt calls the start optimal).
DirectResult SolveByConstraintGeneration(const ControlProblem& problem, const ControlPlan& initial,
                                         const DirectSettings& settings,
                                         const DirectRoundSolver& solve_round);

}  // namespace trackcover::planners
