#pragma once
// Drives an LTI vehicle to a fixed site under |u| <= 1: the equilibrium that holds the site,
// plus a discrete LQR state feedback, saturated. For a single integrator with a small control
// weight this is the deadbeat "full speed, then stop on the site" law.
#include <Eigen/Core>

#include "trackcover/sim/vehicle.hpp"

namespace trackcover::planners {

// Stationary discrete LQR gain K (2 x nx) for cost sum |pos|^2 + 0.01 |other states|^2 +
// control_weight |u|^2, so u = -K (s - s_ref) regulates s to s_ref.
Eigen::MatrixXd DiscreteLqrGain(const sim::DiscreteDynamics& dynamics, double control_weight);

class SiteTracker {
 public:
  // control_weight: R / Q_position of the LQR cost; smaller is more aggressive.
  SiteTracker(const sim::DiscreteDynamics& dynamics, double control_weight);
  void SetSite(const Eigen::Vector2d& site);
  Eigen::Vector2d Control(const Eigen::VectorXd& state) const;
  const Eigen::MatrixXd& Gain() const { return gain_; }

 private:
  sim::DiscreteDynamics dynamics_;
  Eigen::MatrixXd gain_;  // 2 x nx
  Eigen::VectorXd state_ref_;
  Eigen::Vector2d control_ref_ = Eigen::Vector2d::Zero();
};

}  // namespace trackcover::planners
