#include "sites/site_tracking.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace trackcover::planners {

Eigen::MatrixXd DiscreteLqrGain(const sim::DiscreteDynamics& dynamics, double control_weight) {
  const Eigen::MatrixXd& a = dynamics.ad;
  const Eigen::MatrixXd& b = dynamics.bd;
  const int nx = static_cast<int>(a.rows());
  Eigen::MatrixXd q = 1e-2 * Eigen::MatrixXd::Identity(nx, nx);
  q.topLeftCorner(2, 2) = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d r = control_weight * Eigen::Matrix2d::Identity();
  // Riccati recursion to the stationary solution of the discrete algebraic Riccati equation.
  Eigen::MatrixXd p = q;
  for (int iteration = 0; iteration < 100000; ++iteration) {
    const Eigen::MatrixXd btp = b.transpose() * p;
    const Eigen::MatrixXd k = (r + btp * b).ldlt().solve(btp * a);
    const Eigen::MatrixXd next = q + a.transpose() * p * (a - b * k);
    const double change = (next - p).norm();
    p = 0.5 * (next + next.transpose());
    if (change <= 1e-12 * (1.0 + p.norm())) break;
  }
  const Eigen::MatrixXd btp = b.transpose() * p;
  Eigen::MatrixXd gain = (r + btp * b).ldlt().solve(btp * a);
  if (!gain.allFinite()) throw std::runtime_error("LQR gain is not finite");
  return gain;
}

SiteTracker::SiteTracker(const sim::DiscreteDynamics& dynamics, double control_weight)
    : dynamics_(dynamics),
      gain_(DiscreteLqrGain(dynamics, control_weight)),
      state_ref_(Eigen::VectorXd::Zero(dynamics.ad.rows())) {}

void SiteTracker::SetSite(const Eigen::Vector2d& site) {
  // Equilibrium (s*, u*) with position(s*) = site and s* = Ad s* + Bd u*, in least squares
  // (exact for integrators, where u* = 0 and the velocity states are 0).
  const int nx = static_cast<int>(dynamics_.ad.rows());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(nx + 2, nx + 2);
  system.topLeftCorner(nx, nx) = dynamics_.ad - Eigen::MatrixXd::Identity(nx, nx);
  system.topRightCorner(nx, 2) = dynamics_.bd;
  system.block(nx, 0, 2, 2) = Eigen::Matrix2d::Identity();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nx + 2);
  rhs.tail<2>() = site;
  const Eigen::VectorXd solution = system.completeOrthogonalDecomposition().solve(rhs);
  state_ref_ = solution.head(nx);
  control_ref_ = solution.tail<2>();
}

Eigen::Vector2d SiteTracker::Control(const Eigen::VectorXd& state) const {
  const Eigen::Vector2d u = control_ref_ - gain_ * (state - state_ref_);
  return u.cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace trackcover::planners
