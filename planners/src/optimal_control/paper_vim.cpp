#include "optimal_control/paper_vim.hpp"

#include <algorithm>
#include <cmath>

namespace trackcover::planners {

ControlPlan Eq23Control(const ControlPlan& costate_b, double alpha, int steps) {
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

namespace {

// One vehicle's b_k, each from its own sum over the intervals q >= k (Horner's order, from Tf
// back): lambda_{k+1} = sum_{q >= k} (A_d^T)^(q-k) [C^T g(t_{q+1}) + w_{q+1}], w_q the inner
// separation times' A_j^T C^T g of interval q. Fixed-size like ControlProblem's recursion.
template <int NX>
void EulerCostateVehicle(const ControlProblem& problem, int i,
                         const std::vector<Eigen::Vector2d>& g, ControlPlan& costate_b) {
  using State = Eigen::Matrix<double, NX, 1>;
  using StateMatrix = Eigen::Matrix<double, NX, NX>;
  using InputMatrix = Eigen::Matrix<double, NX, 2>;
  const int n = problem.NumVehicles();
  const int steps = problem.NumSteps();
  const int h = problem.SeparationSubsteps();
  const int nx = static_cast<int>(problem.Dynamics(i).ad.rows());
  std::vector<StateMatrix> ad_t;
  std::vector<InputMatrix> bd;
  for (int j = 0; j < h; ++j) {
    ad_t.emplace_back(problem.PartialDynamics(i, j).ad.transpose());
    bd.emplace_back(problem.PartialDynamics(i, j).bd);
  }
  const auto at = [&](int q, int j) -> const Eigen::Vector2d& { return g[(q * h + j) * n + i]; };
  // w_q once per interval: it is not nested.
  std::vector<State> inner(steps + 1, State::Zero(nx));
  State position_gradient = State::Zero(nx);
  for (int q = 0; q < steps; ++q) {
    for (int j = 0; j + 1 < h; ++j) {
      if (at(q, j).isZero()) continue;
      position_gradient.template head<2>() = at(q, j);
      inner[q] += ad_t[j] * position_gradient;
    }
  }
  for (int k = 0; k < steps; ++k) {
    State lambda = State::Zero(nx);
    for (int q = steps - 1; q >= k; --q) {
      lambda = ad_t[h - 1] * lambda + inner[q + 1];
      lambda.template head<2>() += at(q, h - 1);
    }
    Eigen::Vector2d b = bd[h - 1].transpose() * lambda;
    for (int j = 0; j + 1 < h; ++j) {
      if (at(k, j).isZero()) continue;
      position_gradient.template head<2>() = at(k, j);
      b += bd[j].transpose() * position_gradient;
    }
    costate_b[k][i] = b;
  }
}

double MaxDifference(const ControlPlan& a, const ControlPlan& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      worst = std::max(worst, (a[k][i] - b[k][i]).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

}  // namespace

ControlPlan EulerCostateProducts(const ControlProblem& problem,
                                 const std::vector<Eigen::Vector2d>& state_gradient) {
  const int n = problem.NumVehicles();
  ControlPlan costate_b(problem.NumSteps(), std::vector<Eigen::Vector2d>(n));
  for (int i = 0; i < n; ++i) {
    switch (problem.Dynamics(i).ad.rows()) {
      case 2:
        EulerCostateVehicle<2>(problem, i, state_gradient, costate_b);
        break;
      case 4:
        EulerCostateVehicle<4>(problem, i, state_gradient, costate_b);
        break;
      default:
        EulerCostateVehicle<Eigen::Dynamic>(problem, i, state_gradient, costate_b);
    }
  }
  return costate_b;
}

PaperRoundResult PaperVimRound(const ControlProblem& problem,
                               const SeparationMultipliers& multipliers,
                               const PaperVimSettings& settings, int max_iterations, ControlPlan& u,
                               const std::function<void(const ProblemValue&, double)>& on_iteration,
                               const std::function<void()>& before_evaluation,
                               int first_iteration) {
  PaperRoundResult result;
  ControlPlan costate_b;
  // u* of eq. 23 at u: eq. 24 forward, eq. 26 backward, then the control law.
  const auto law = [&](ProblemValue* value) {
    before_evaluation();
    const ProblemValue v = problem.Evaluate(u, multipliers, nullptr, &costate_b);
    ++result.evaluations;
    if (settings.integrals == NestedIntegrals::kEuler) {
      costate_b = EulerCostateProducts(problem, problem.StateGradient());
    }
    if (value) *value = v;
    // || P_box(u + dPhi/du) - u ||_inf, dPhi/du_k = B_d^T lambda_{k+1} - 2 alpha u_k / K: the
    // first-order test (first_order_optimality.hpp).
    const double weight = 2.0 * problem.Alpha() / problem.NumSteps();
    result.stationarity = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
      for (std::size_t i = 0; i < u[k].size(); ++i) {
        const Eigen::Vector2d moved =
            (u[k][i] + costate_b[k][i] - weight * u[k][i]).cwiseMax(-1.0).cwiseMin(1.0);
        result.stationarity =
            std::max(result.stationarity, (moved - u[k][i]).cwiseAbs().maxCoeff());
      }
    }
    return Eq23Control(costate_b, problem.Alpha(), problem.NumSteps());
  };
  ControlPlan target = law(nullptr);
  result.residual = MaxDifference(target, u);
  for (; result.iterations < max_iterations; ++result.iterations) {
    if (result.residual <= settings.tolerance) break;
    if (result.stationarity <= settings.stationarity_stop) break;
    const int l = settings.first_iteration + first_iteration + result.iterations;
    const double beta = settings.relaxation == PaperRelaxation::kNone ? 1.0 : 2.0 / (l + 2.0);
    for (std::size_t k = 0; k < u.size(); ++k) {
      for (std::size_t i = 0; i < u[k].size(); ++i) u[k][i] += beta * (target[k][i] - u[k][i]);
    }
    const double change = beta * result.residual;
    ProblemValue value;
    target = law(&value);
    result.residual = MaxDifference(target, u);
    on_iteration(value, change);
  }
  result.converged =
      result.residual <= settings.tolerance || result.stationarity <= settings.stationarity_stop;
  return result;
}

}  // namespace trackcover::planners
