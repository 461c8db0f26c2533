#include "vim_optimizer.hpp"

#include <algorithm>
#include <cmath>

namespace trackcover::planners {
namespace {

double Dot(const ControlPlan& a, const ControlPlan& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) sum += a[k][i].dot(b[k][i]);
  }
  return sum;
}

// The Hamiltonian's maximiser over the box, per step and vehicle.
ControlPlan HamiltonianMaximiser(const ControlPlan& costate_b, double alpha, int steps) {
  ControlPlan target = costate_b;
  for (auto& row : target) {
    for (Eigen::Vector2d& u : row) {
      if (alpha > 0.0) {
        u = (u * (steps / (2.0 * alpha))).cwiseMax(-1.0).cwiseMin(1.0);
      } else {
        u = u.unaryExpr([](double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); });
      }
    }
  }
  return target;
}

// sat(u + sigma g): the gradient step projected onto the control bounds.
ControlPlan ProjectedTarget(const ControlPlan& u, const ControlPlan& grad, double sigma) {
  ControlPlan direction = u;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t i = 0; i < u[k].size(); ++i) {
      direction[k][i] = (u[k][i] + sigma * grad[k][i]).cwiseMax(-1.0).cwiseMin(1.0);
    }
  }
  return direction;
}

}  // namespace

VimResult RunVim(const ControlProblem& problem, ControlPlan initial, const VimSettings& settings) {
  VimResult result;
  SeparationMultipliers multipliers;
  multipliers.rho = settings.initial_rho;
  ControlPlan u = std::move(initial);
  ControlPlan grad, costate_b;
  ProblemValue value = problem.Evaluate(u, multipliers, &grad, &costate_b);
  result.merit_history.push_back(value.merit);
  result.coverage_history.push_back(value.coverage);
  const int steps = problem.NumSteps();
  double previous_violation = -1.0;
  double grad_max = 0.0;
  for (const auto& row : grad) {
    for (const Eigen::Vector2d& g : row) grad_max = std::max(grad_max, g.cwiseAbs().maxCoeff());
  }
  // First spectral step: the largest gradient component moves u by 1.
  const double sigma_scale = grad_max > 0.0 ? 1.0 / grad_max : 1.0;
  double sigma = sigma_scale;

  for (int round = 0; round < settings.max_rounds; ++round) {
    bool round_converged = false;
    for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
      // sigma = K / (2 alpha) gives eq. 23 exactly, u* = sat(K B^T lambda / (2 alpha)); the
      // spectral step sigma_BB relaxes it to sat(u + sigma dPhi/du), same costate, same bounds.
      ControlPlan direction = settings.update == VimUpdate::kHamiltonian
                                  ? HamiltonianMaximiser(costate_b, problem.Alpha(), steps)
                                  : ProjectedTarget(u, grad, sigma);
      double max_step = 0.0;
      for (int k = 0; k < steps; ++k) {
        for (std::size_t i = 0; i < u[k].size(); ++i) {
          direction[k][i] -= u[k][i];
          max_step = std::max(max_step, direction[k][i].cwiseAbs().maxCoeff());
        }
      }
      // u* maximises the concave Hamiltonian, so u* - u is an ascent direction of Phi.
      const double slope = Dot(grad, direction);
      // slope is the Hamiltonian gap sum_k H(u*) - H(u) >= 0 (to first order), zero exactly at
      // a point that meets the Euler-Lagrange conditions with the bounds: the stationarity test.
      if (slope <= settings.tolerance_gap * std::max(std::abs(value.merit), 1e-12) ||
          max_step == 0.0) {
        round_converged = true;
        break;
      }
      double beta = 1.0;
      bool accepted = false;
      ControlPlan candidate = u;
      ProblemValue candidate_value;
      while (beta >= 1e-7) {
        for (int k = 0; k < steps; ++k) {
          for (std::size_t i = 0; i < u[k].size(); ++i) {
            candidate[k][i] = u[k][i] + beta * direction[k][i];
          }
        }
        candidate_value = problem.Evaluate(candidate, multipliers);
        ++result.evaluations;
        if (candidate_value.merit >= value.merit + 1e-4 * beta * slope) {
          accepted = true;
          break;
        }
        beta *= 0.5;
      }
      if (!accepted) {
        round_converged = true;  // no ascent left at machine resolution: a stationary point
        break;
      }
      const double merit_change =
          std::abs(candidate_value.merit - value.merit) / std::max(std::abs(value.merit), 1e-12);
      const double control_change = beta * max_step;
      ControlPlan previous_u = std::move(u);
      ControlPlan previous_grad = grad;
      u = std::move(candidate);
      value = problem.Evaluate(u, multipliers, &grad, &costate_b);
      // Barzilai-Borwein step for the ascent: sigma = s.s / (-s.y).
      double ss = 0.0, sy = 0.0;
      for (int k = 0; k < steps; ++k) {
        for (std::size_t i = 0; i < u[k].size(); ++i) {
          const Eigen::Vector2d step = u[k][i] - previous_u[k][i];
          ss += step.squaredNorm();
          sy += step.dot(grad[k][i] - previous_grad[k][i]);
        }
      }
      sigma = sy < 0.0 ? std::clamp(ss / -sy, 1e-3 * sigma_scale, 1e9 * sigma_scale)
                       : 1e3 * sigma_scale;
      ++result.evaluations;
      ++result.iterations;
      result.merit_history.push_back(value.merit);
      result.coverage_history.push_back(value.coverage);
      if (beta == 1.0 && merit_change < settings.tolerance_merit &&
          control_change < settings.tolerance_control) {
        round_converged = true;
        break;
      }
    }
    if (value.max_violation <= settings.max_violation) {
      result.converged = round_converged;
      break;
    }
    // Separation still violated: raise the multipliers (and the weight if progress is slow).
    if (previous_violation < 0.0 || value.max_violation > 0.25 * previous_violation) {
      multipliers.rho *= 10.0;
    }
    previous_violation = value.max_violation;
    problem.UpdateMultipliers(u, multipliers);
    value = problem.Evaluate(u, multipliers, &grad, &costate_b);
    result.converged = false;
  }
  result.controls = std::move(u);
  result.value = value;
  return result;
}

}  // namespace trackcover::planners
