#pragma once
// The variational iteration on the Euler-Lagrange conditions (eq. 19-26), made consistent
// (READING-NOTES 6): each iteration integrates the state forward from T0, the costate
// backward from Tf, takes the control that maximises the Hamiltonian pointwise,
//   u* = sat(K B_d^T lambda / (2 alpha))            (eq. 23 with the bounds of eq. 2),
// and moves towards it, u <- u + beta (u* - u), with beta halved until Phi rises (Armijo), so
// no accepted iteration lowers the merit. The separation constraints enter through an
// augmented Lagrangian whose multipliers gamma are updated between rounds.
#include <vector>

#include "control_problem.hpp"

namespace trackcover::planners {

enum class VimUpdate {
  kHamiltonian,       // u <- u + beta (u* - u), u* the Hamiltonian's maximiser (eq. 23)
  kSpectralGradient,  // u* = sat(u + sigma dPhi/du) with a Barzilai-Borwein sigma
};

struct VimSettings {
  VimUpdate update = VimUpdate::kHamiltonian;
  int max_iterations = 300;         // per augmented-Lagrangian round
  int max_rounds = 8;               // multiplier updates
  double tolerance_merit = 1e-6;    // relative change of Phi
  double tolerance_control = 1e-4;  // max |u change| per full-step iteration
  double tolerance_gap = 1e-4;      // Hamiltonian gap relative to |Phi|
  double max_violation = 1e-3;      // m^2: separation counted as met below this
  double initial_rho = 1e-5;        // small: coverage first; tightened by 10x per slow round
};

struct VimResult {
  ControlPlan controls;
  ProblemValue value;
  int iterations = 0;
  int evaluations = 0;  // of Phi, with or without gradient
  bool converged = false;
  std::vector<double> merit_history;     // Phi after every accepted iteration
  std::vector<double> coverage_history;  // J (planner grid) alongside
};

VimResult RunVim(const ControlProblem& problem, ControlPlan initial, const VimSettings& settings);

}  // namespace trackcover::planners
