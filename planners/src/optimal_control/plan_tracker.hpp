#pragma once
// Flies a planned open-loop control history in the closed-loop world: the planned control as
// feed-forward plus LQR feedback on the deviation from the planned state, saturated. With no
// contacts the deviation is zero and the world reproduces the plan exactly.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "optimal_control/control_problem.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

class PlanTracker {
 public:
  PlanTracker() = default;
  // `plan` is on a grid of `plan_steps` over the horizon; the world's step count must be a
  // multiple of it (each planned control is held for that many world steps).
  PlanTracker(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> initial_states,
              const ControlPlan& plan, double feedback_weight);

  // Replace the plan from world step `from_step` on (receding horizon), starting at `states`:
  // each control of `plan` held `hold` world steps (the tracker's own plan may have another
  // hold: a baseline's world-step controls).
  void Replace(int from_step, std::span<const Eigen::VectorXd> states, const ControlPlan& plan,
               int hold);

  Eigen::Vector2d Control(int world_step, int vehicle, const Eigen::VectorXd& state) const;
  // Planned positions at world steps 0..K for one vehicle.
  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const;

 private:
  void RollOut(int from_step, std::span<const Eigen::VectorXd> states, const ControlPlan& plan,
               int hold);

  int world_steps_ = 0;
  std::vector<sim::DiscreteDynamics> discrete_;  // at the world step
  std::vector<Eigen::MatrixXd> gains_;
  std::vector<std::vector<Eigen::Vector2d>> feedforward_;  // [k][i], world steps
  std::vector<std::vector<Eigen::VectorXd>> reference_;    // [k][i], k = 0..K
};

}  // namespace trackcover::planners
