#pragma once
// The SNMP optimal-control problem (eq. 16-17) on a planner time grid, shared by the VIM and
// direct planners: maximise
//   Phi(u) = (1/K) sum_{k=1..K} [ sum_i P_d(s_i(t_k), t_k) - alpha |u_{k-1}|^2 - AL_k ]
// over piecewise-constant controls |u| <= 1 with exact ZOH dynamics, where AL_k is the
// augmented-Lagrangian term of the FoV-separation constraints
//   c_il = (r_i + r_l)^2 - ||s_i - s_l||^2 <= 0.
// The gradient comes from the discrete Euler-Lagrange (costate) recursion, integrated backward
// from Tf, which is O(n K) per evaluation (the paper's nested integrals as running sums).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/vehicle.hpp"

namespace trackcover::planners {

using ControlPlan = std::vector<std::vector<Eigen::Vector2d>>;  // [k][i], k = 0..K-1

// Multipliers and penalty weight of the augmented Lagrangian; only active pairs are stored.
struct SeparationMultipliers {
  double rho = 1e-2;
  std::unordered_map<std::uint64_t, double> gamma;  // key (k * n + i) * n + l, i < l
};

struct ProblemValue {
  double merit = 0.0;          // Phi
  double coverage = 0.0;       // J on the planner grid: (1/K) sum_k sum_i P_d
  double control_cost = 0.0;   // (1/K) sum_k alpha |u_k|^2
  double penalty = 0.0;        // (1/K) sum_k AL_k
  double max_violation = 0.0;  // max c_il over k = 1..K (clipped at 0), m^2
};

class ControlProblem {
 public:
  // coverage holds f_X at the planner times: index first_step + k - 1 is t_k of this problem.
  ControlProblem(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> initial_states,
                 const sim::FastCoverage& coverage, int first_step, int steps, double alpha);

  int NumVehicles() const { return n_; }
  int NumSteps() const { return steps_; }
  double StepSeconds() const { return dt_; }
  const sim::DiscreteDynamics& Dynamics(int i) const { return discrete_[i]; }

  // Positions s_i(t_k) for k = 1..K (row k - 1).
  sim::NetworkPositions Rollout(const ControlPlan& u) const;
  // Phi and, if grad is given, dPhi/du (the costate is returned through `costate_b`, the
  // per-step B_d^T lambda_{k+1} products, when asked for: VIM's control law needs it).
  ProblemValue Evaluate(const ControlPlan& u, const SeparationMultipliers& multipliers,
                        ControlPlan* grad = nullptr, ControlPlan* costate_b = nullptr) const;
  // gamma <- max(0, gamma + rho c) for every pair that is active or violated.
  void UpdateMultipliers(const ControlPlan& u, SeparationMultipliers& multipliers) const;
  // Separation violation and its gradient terms at one time row.
  double MaxViolation(const sim::NetworkPositions& positions) const;

  const std::vector<double>& Radii() const { return radii_; }
  const sim::FastCoverage& Coverage() const { return coverage_; }
  int FirstStep() const { return first_step_; }
  std::span<const Eigen::VectorXd> InitialStates() const { return initial_; }
  double Alpha() const { return alpha_; }

 private:
  // Calls f(i, l, c) for every pair whose FoVs are within `slack` metres of touching.
  template <typename F>
  void ForNearPairs(const std::vector<Eigen::Vector2d>& row, double slack, F&& f) const;
  std::uint64_t Key(int k, int i, int l) const {
    return (static_cast<std::uint64_t>(k) * n_ + i) * n_ + l;
  }

  int n_;
  int steps_;
  int first_step_;
  double dt_;
  double alpha_;
  double max_radius_;
  std::vector<double> radii_;
  std::vector<Eigen::VectorXd> initial_;
  std::vector<sim::DiscreteDynamics> discrete_;
  const sim::FastCoverage& coverage_;
};

}  // namespace trackcover::planners
