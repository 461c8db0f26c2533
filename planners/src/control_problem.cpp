#include "control_problem.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace trackcover::planners {

ControlProblem::ControlProblem(const sim::Scenario& scenario,
                               std::span<const Eigen::VectorXd> initial_states,
                               const sim::FastCoverage& coverage, int first_step, int steps,
                               double alpha)
    : n_(scenario.NumSensors()),
      steps_(steps),
      first_step_(first_step),
      dt_((scenario.tf - scenario.t0) / coverage.NumTimes()),
      alpha_(alpha),
      max_radius_(0.0),
      initial_(initial_states.begin(), initial_states.end()),
      coverage_(coverage) {
  if (first_step + steps > coverage.NumTimes()) {
    throw std::invalid_argument("ControlProblem: steps beyond the coverage time grid");
  }
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    radii_.push_back(sensor.fov_radius);
    max_radius_ = std::max(max_radius_, sensor.fov_radius);
    discrete_.push_back(sim::Discretize(sensor.dynamics, dt_));
  }
}

sim::NetworkPositions ControlProblem::Rollout(const ControlPlan& u) const {
  sim::NetworkPositions positions(steps_, std::vector<Eigen::Vector2d>(n_));
  for (int i = 0; i < n_; ++i) {
    Eigen::VectorXd s = initial_[i];
    const sim::DiscreteDynamics& d = discrete_[i];
    for (int k = 0; k < steps_; ++k) {
      s = d.ad * s + d.bd * u[k][i];
      positions[k][i] = s.head<2>();
    }
  }
  return positions;
}

template <typename F>
void ControlProblem::ForNearPairs(const std::vector<Eigen::Vector2d>& row, double slack,
                                  F&& f) const {
  // Sweep over x: only pairs whose x-distance is below the largest reach can interact.
  std::vector<int> order(n_);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return row[a].x() < row[b].x() || (row[a].x() == row[b].x() && a < b);
  });
  const double reach_max = 2.0 * max_radius_ + slack;
  for (int a = 0; a < n_; ++a) {
    for (int b = a + 1; b < n_; ++b) {
      const int i = std::min(order[a], order[b]);
      const int l = std::max(order[a], order[b]);
      if (row[order[b]].x() - row[order[a]].x() > reach_max) break;
      const double reach = radii_[i] + radii_[l] + slack;
      const double d2 = (row[i] - row[l]).squaredNorm();
      if (d2 >= reach * reach) continue;
      const double r = radii_[i] + radii_[l];
      f(i, l, r * r - d2);
    }
  }
}

double ControlProblem::MaxViolation(const sim::NetworkPositions& positions) const {
  double worst = 0.0;
  for (const auto& row : positions) {
    ForNearPairs(row, 0.0, [&](int, int, double c) { worst = std::max(worst, c); });
  }
  return worst;
}

ProblemValue ControlProblem::Evaluate(const ControlPlan& u, const SeparationMultipliers& mult,
                                      ControlPlan* grad, ControlPlan* costate_b) const {
  const sim::NetworkPositions positions = Rollout(u);
  const double inv_k = 1.0 / steps_;
  ProblemValue value;
  // dPhi/ds_i(t_k), k = 1..K (row k - 1).
  sim::NetworkPositions g;
  if (grad || costate_b)
    g.assign(steps_, std::vector<Eigen::Vector2d>(n_, Eigen::Vector2d::Zero()));
  // AL term psi(c) = (max(0, gamma + rho c)^2 - gamma^2) / (2 rho): pairs near contact, plus
  // every pair that still carries a multiplier.
  auto add_pair = [&](int k, int i, int l, double c, double gamma) {
    const double active = std::max(0.0, gamma + mult.rho * c);
    value.penalty += (active * active - gamma * gamma) / (2.0 * mult.rho);
    if (!g.empty() && active > 0.0) {
      // dpsi/dc = active; dc/ds_i = -2 (s_i - s_l).
      const Eigen::Vector2d dc = -2.0 * (positions[k][i] - positions[k][l]);
      g[k][i] -= inv_k * active * dc;
      g[k][l] += inv_k * active * dc;
    }
  };
  for (int k = 0; k < steps_; ++k) {
    const std::vector<Eigen::Vector2d>& row = positions[k];
    for (int i = 0; i < n_; ++i) {
      Eigen::Vector2d dp;
      value.coverage += coverage_.Pd(first_step_ + k, row[i], radii_[i], g.empty() ? nullptr : &dp);
      if (!g.empty()) g[k][i] += inv_k * dp;
      value.control_cost += alpha_ * u[k][i].squaredNorm();
    }
    ForNearPairs(row, 0.0, [&](int i, int l, double c) {
      value.max_violation = std::max(value.max_violation, c);
      const auto it = mult.gamma.find(Key(k, i, l));
      if (it == mult.gamma.end()) add_pair(k, i, l, c, 0.0);
    });
  }
  for (const auto& [key, gamma] : mult.gamma) {
    const int k = static_cast<int>(key / (static_cast<std::uint64_t>(n_) * n_));
    const int i = static_cast<int>((key / n_) % n_);
    const int l = static_cast<int>(key % n_);
    const std::vector<Eigen::Vector2d>& row = positions[k];
    const double r = radii_[i] + radii_[l];
    add_pair(k, i, l, r * r - (row[i] - row[l]).squaredNorm(), gamma);
  }
  value.coverage *= inv_k;
  value.control_cost *= inv_k;
  value.penalty *= inv_k;
  value.merit = value.coverage - value.control_cost - value.penalty;

  if (!g.empty()) {
    // Costate, backward from Tf: lambda_K = C^T g_K, lambda_k = A_d^T lambda_{k+1} + C^T g_k;
    // dPhi/du_k = B_d^T lambda_{k+1} - (2 alpha / K) u_k.
    if (grad) grad->assign(steps_, std::vector<Eigen::Vector2d>(n_));
    if (costate_b) costate_b->assign(steps_, std::vector<Eigen::Vector2d>(n_));
    for (int i = 0; i < n_; ++i) {
      const sim::DiscreteDynamics& d = discrete_[i];
      Eigen::VectorXd lambda = Eigen::VectorXd::Zero(d.ad.rows());
      for (int k = steps_ - 1; k >= 0; --k) {
        lambda = d.ad.transpose() * lambda;
        lambda.head<2>() += g[k][i];
        const Eigen::Vector2d btl = d.bd.transpose() * lambda;  // lambda_{k+1} in paper indexing
        if (costate_b) (*costate_b)[k][i] = btl;
        if (grad) (*grad)[k][i] = btl - 2.0 * alpha_ * inv_k * u[k][i];
      }
    }
  }
  return value;
}

void ControlProblem::UpdateMultipliers(const ControlPlan& u, SeparationMultipliers& mult) const {
  const sim::NetworkPositions positions = Rollout(u);
  for (auto& [key, gamma] : mult.gamma) {
    const int k = static_cast<int>(key / (static_cast<std::uint64_t>(n_) * n_));
    const int i = static_cast<int>((key / n_) % n_);
    const int l = static_cast<int>(key % n_);
    const double r = radii_[i] + radii_[l];
    gamma = std::max(
        0.0, gamma + mult.rho * (r * r - (positions[k][i] - positions[k][l]).squaredNorm()));
  }
  for (int k = 0; k < steps_; ++k) {
    ForNearPairs(positions[k], 0.0, [&](int i, int l, double c) {
      if (c > 0.0) mult.gamma.try_emplace(Key(k, i, l), mult.rho * c);
    });
  }
  std::erase_if(mult.gamma, [](const auto& entry) { return entry.second == 0.0; });
}

}  // namespace trackcover::planners
