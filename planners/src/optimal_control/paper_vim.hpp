#pragma once
// The paper's variational iteration (section IV, eq. 23-26) as written, on the discretised
// problem of control_problem.hpp, with the consistency fixes of READING-NOTES 6:
//   - the costate is integrated backward from its terminal condition lambda(Tf) = 0 (eq. 20),
//     the state forward from s(T0) = s0 (eq. 24); eq. 26 integrates both from T0;
//   - the correction functional keeps its lambda' term (eq. 26 drops it), so the iteration is
//     lambda^(l+1)(t) = int_t^Tf [A^T lambda + g(s^l(sigma))] dsigma with s^l from eq. 24 of
//     u^l, and the linear part A^T lambda is integrated exactly (VIM's Lagrange multiplier for
//     lambda' + A^T lambda; with A = 0, as on the paper scenarios, this is eq. 26 itself);
//   - the control law of eq. 23 is saturated to the bounds of eq. 2.
// In the maximisation form of ControlProblem (Phi = J - (1/K) sum alpha |u|^2 - penalty):
//   u^(l+1)_k = sat(K B_d^T lambda^l_{k+1} / (2 alpha)),
// lambda^l the costate of the trajectory flown with u^l. Iterating u or lambda is the same
// iteration; its fixed points are those of eq. 23 with the bounds. g carries the separation
// constraints through the augmented Lagrangian's multipliers (eq. 19's gamma term), the same
// ones the default method uses (vim_optimizer.hpp runs the rounds).
//
// The nested integrals (the state of eq. 24 inside the costate's integral of eq. 26): the
// costate's integral at each collocation time either by a fresh Euler sum from Tf, O(n K^2)
// per iteration as the paper counts, or as a running sum carried from one time to the next,
// O(n K) (ControlProblem::Evaluate's recursion): the same numbers, in the same order. The state
// is the problem's rollout in both (its separation search needs it anyway).
//
// Stabilisation: with the paper's small alpha the control law is bang-bang (K / (2 alpha) is
// 5e5 at K = 100), and the undamped iteration does not converge: a sensor driven at the mass at
// full speed overshoots it, the next costate points back, and the controls flip between the
// bounds every iteration (docs/vim.md, "The paper's VIM", measured). The least that makes it
// settle is a relaxation of the correction, u <- u + beta_l (u* - u), with the open-loop
// sequence beta_l = 2 / (l + 2) over the run's iterations l (the conditional-gradient step:
// u* is the vertex that maximises the linearised Hamiltonian, so this is Frank-Wolfe's method,
// which needs no step-size constant). A fixed beta, one adapted to the residual, and continuation
// in alpha were tried and do worse (docs/vim.md).
#include <functional>
#include <vector>

#include "optimal_control/control_problem.hpp"

namespace trackcover::planners {

enum class NestedIntegrals {
  kEuler,        // a fresh Euler sum per collocation time: O(n K^2) per iteration
  kRunningSums,  // sums carried from one time to the next: O(n K) per iteration
};

// Eq. 23 with the bounds of eq. 2, per step, vehicle and component:
// u_k = sat(K b_k / (2 alpha)) with b_k = B_d^T lambda_{k+1} (ControlProblem::Evaluate's
// costate products); alpha = 0 gives its limit, the sign of b_k.
ControlPlan Eq23Control(const ControlPlan& costate_b, double alpha, int steps);

// The costate products b_k of ControlProblem::Evaluate from dPhi/ds at the separation times
// (ControlProblem::StateGradient), each integrated by its own Euler sum from Tf back to
// t_{k+1}: O(n K^2). The same operations, in the same order, as Evaluate's recursion.
ControlPlan EulerCostateProducts(const ControlProblem& problem,
                                 const std::vector<Eigen::Vector2d>& state_gradient);

enum class PaperRelaxation {
  kNone,      // beta = 1: the iteration as written
  kOpenLoop,  // beta_l = 2 / (l + 2)
};

struct PaperVimSettings {
  NestedIntegrals integrals = NestedIntegrals::kRunningSums;
  PaperRelaxation relaxation = PaperRelaxation::kOpenLoop;
  double tolerance = 1e-3;  // fixed-point residual max |u* - u| counted as converged
  // ... and a round also ends when || P_box(u + dPhi/du) - u ||_inf is at most this (the
  // first-order test, first_order_optimality.hpp; 0: never). RunVim sets it.
  double stationarity_stop = 0.0;
  // l of the first iteration: a refinement continues its coarse level's sequence (RunVim).
  int first_iteration = 0;
};

struct PaperRoundResult {
  bool converged = false;  // the fixed-point residual fell to the tolerance
  int iterations = 0;
  int evaluations = 0;
  double residual = 0.0;      // max |u* - u| at the round's end
  double stationarity = 0.0;  // || P_box(u + dPhi/du) - u ||_inf there
};

// One round of the iteration at fixed multipliers, from u (overwritten with the last iterate).
// first_iteration: l of its first iteration (the iterations of the run's earlier rounds, plus
// settings.first_iteration). on_iteration(value, change) runs after every iteration, with the
// largest control change; before_evaluation before every evaluation (a stop check may throw).
PaperRoundResult PaperVimRound(const ControlProblem& problem,
                               const SeparationMultipliers& multipliers,
                               const PaperVimSettings& settings, int max_iterations, ControlPlan& u,
                               const std::function<void(const ProblemValue&, double)>& on_iteration,
                               const std::function<void()>& before_evaluation, int first_iteration);

}  // namespace trackcover::planners
