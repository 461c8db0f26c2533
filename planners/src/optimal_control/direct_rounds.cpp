#include "optimal_control/direct_rounds.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <string>
#include <tuple>

namespace trackcover::planners {

bool PairStep::operator<(const PairStep& o) const {
  return std::tie(k, j, i, l) < std::tie(o.k, o.j, o.i, o.l);
}

namespace {

// Pair-steps within `slack` metres of touching in the rollout of `u`, at every separation time.
std::set<PairStep> NearPairs(const ControlProblem& problem, const ControlPlan& u, double slack) {
  const sim::NetworkPositions fine = problem.FineRollout(u);
  const int h = problem.SeparationSubsteps();
  std::set<PairStep> pairs;
  const int n = problem.NumVehicles();
  for (std::size_t m = 0; m < fine.size(); ++m) {
    for (int i = 0; i < n; ++i) {
      for (int l = i + 1; l < n; ++l) {
        const double reach = problem.Required(static_cast<int>(m), i, l) + slack;
        if ((fine[m][i] - fine[m][l]).squaredNorm() < reach * reach) {
          pairs.insert({static_cast<int>(m) / h, static_cast<int>(m) % h, i, l});
        }
      }
    }
  }
  return pairs;
}

}  // namespace

DirectResult SolveByConstraintGeneration(const ControlProblem& problem, const ControlPlan& initial,
                                         const DirectSettings& settings,
                                         const DirectRoundSolver& solve_round) {
  DirectResult result;
  result.controls = initial;
  result.status = "not started (no time left)";
  std::set<PairStep> pairs = NearPairs(problem, initial, 2.0);
  ControlPlan grad;
  problem.Evaluate(initial, SeparationMultipliers{}, &grad);
  double grad_max = 0.0;
  for (const auto& row : grad) {
    for (const Eigen::Vector2d& g : row) grad_max = std::max(grad_max, g.cwiseAbs().maxCoeff());
  }
  const double objective_scale = grad_max > 0.0 ? std::clamp(1.0 / grad_max, 1.0, 1e8) : 1.0;
  const auto start = std::chrono::steady_clock::now();
  bool pairs_complete = false;
  bool solved_last = false;
  for (int round = 0; round < settings.max_constraint_rounds; ++round) {
    const double remaining =
        settings.max_seconds -
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (remaining <= 0.0) break;
    const DirectRound solved =
        solve_round(result.controls, std::vector<PairStep>(pairs.begin(), pairs.end()), remaining,
                    objective_scale);
    result.iterations += solved.iterations;
    result.status = solved.status;
    solved_last = solved.solved;
    result.separation_constraints = static_cast<int>(pairs.size());
    if (!solved.controls.empty()) result.controls = solved.controls;
    result.objective_history.push_back(
        problem.Evaluate(result.controls, SeparationMultipliers{}).merit);
    const std::set<PairStep> violated = NearPairs(problem, result.controls, 0.0);
    const std::size_t before = pairs.size();
    pairs.insert(violated.begin(), violated.end());
    pairs_complete = pairs.size() == before;
    if (pairs_complete) break;
  }
  // Separated as VIM counts it (VimSettings::max_violation): a solver can also end on a point
  // that breaks constraints it holds.
  const double violation = problem.MaxViolation(result.controls);
  result.converged = solved_last && violation <= 1e-3;
  if (violation > 1e-3) {
    result.status += " (separation violated by " + std::to_string(violation) + " m^2" +
                     (pairs_complete ? ")" : ", constraint generation unfinished)");
  }
  return result;
}

}  // namespace trackcover::planners
