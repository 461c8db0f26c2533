#include "optimal_control/plan_tracker.hpp"

#include <stdexcept>

#include "sites/site_tracking.hpp"

namespace trackcover::planners {

PlanTracker::PlanTracker(const sim::Scenario& scenario,
                         std::span<const Eigen::VectorXd> initial_states, const ControlPlan& plan,
                         double feedback_weight)
    : world_steps_(scenario.NumSteps()) {
  const int plan_steps = static_cast<int>(plan.size());
  if (plan_steps <= 0 || world_steps_ % plan_steps != 0) {
    throw std::invalid_argument("plan steps must divide the world's steps");
  }
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    discrete_.push_back(sim::Discretize(sensor.dynamics, scenario.time_step));
    gains_.push_back(DiscreteLqrGain(discrete_.back(), feedback_weight));
  }
  feedforward_.assign(world_steps_, {});
  reference_.assign(world_steps_ + 1, {});
  RollOut(0, initial_states, plan, world_steps_ / plan_steps);
}

void PlanTracker::Replace(int from_step, std::span<const Eigen::VectorXd> states,
                          const ControlPlan& plan, int hold) {
  if (hold < 1 || static_cast<int>(plan.size()) * hold < world_steps_ - from_step) {
    throw std::invalid_argument("PlanTracker::Replace: the plan ends before the horizon");
  }
  RollOut(from_step, states, plan, hold);
}

void PlanTracker::RollOut(int from_step, std::span<const Eigen::VectorXd> states,
                          const ControlPlan& plan, int hold) {
  const int n = static_cast<int>(discrete_.size());
  reference_[from_step].assign(states.begin(), states.end());
  for (int k = from_step; k < world_steps_; ++k) {
    const std::vector<Eigen::Vector2d>& u = plan[(k - from_step) / hold];
    feedforward_[k] = u;
    reference_[k + 1].resize(n);
    for (int i = 0; i < n; ++i) {
      reference_[k + 1][i] = discrete_[i].ad * reference_[k][i] + discrete_[i].bd * u[i];
    }
  }
}

Eigen::Vector2d PlanTracker::Control(int world_step, int vehicle,
                                     const Eigen::VectorXd& state) const {
  const Eigen::VectorXd deviation = state - reference_[world_step][vehicle];
  if (deviation.isZero(0.0)) return feedforward_[world_step][vehicle];
  const Eigen::Vector2d u = feedforward_[world_step][vehicle] - gains_[vehicle] * deviation;
  return u.cwiseMax(-1.0).cwiseMin(1.0);
}

std::vector<Eigen::Vector2d> PlanTracker::PlannedPath(int vehicle) const {
  std::vector<Eigen::Vector2d> path;
  for (const auto& row : reference_) path.push_back(row[vehicle].head<2>());
  return path;
}

}  // namespace trackcover::planners
