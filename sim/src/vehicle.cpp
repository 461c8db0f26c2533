#include "trackcover/sim/vehicle.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace trackcover::sim {

VehicleDynamics VehicleDynamics::SingleIntegrator(double max_speed) {
  VehicleDynamics d;
  d.kind = DynamicsKind::kSingleIntegrator;
  d.a = Eigen::MatrixXd::Zero(2, 2);
  d.b = max_speed * Eigen::MatrixXd::Identity(2, 2);
  return d;
}

VehicleDynamics VehicleDynamics::DoubleIntegrator(double max_accel, double damping) {
  VehicleDynamics d;
  d.kind = DynamicsKind::kDoubleIntegrator;
  d.a = Eigen::MatrixXd::Zero(4, 4);
  d.a.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity();
  d.a.block<2, 2>(2, 2) = -damping * Eigen::Matrix2d::Identity();
  d.b = Eigen::MatrixXd::Zero(4, 2);
  d.b.block<2, 2>(2, 0) = max_accel * Eigen::Matrix2d::Identity();
  return d;
}

VehicleDynamics VehicleDynamics::General(Eigen::MatrixXd a, Eigen::MatrixXd b) {
  VehicleDynamics d;
  d.kind = DynamicsKind::kGeneralLti;
  d.a = std::move(a);
  d.b = std::move(b);
  return d;
}

DiscreteDynamics Discretize(const VehicleDynamics& dynamics, double dt) {
  // exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]]: exact for inputs held over the step.
  const int nx = dynamics.StateDim();
  const int nu = static_cast<int>(dynamics.b.cols());
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(nx + nu, nx + nu);
  augmented.topLeftCorner(nx, nx) = dynamics.a * dt;
  augmented.topRightCorner(nx, nu) = dynamics.b * dt;
  const Eigen::MatrixXd e = augmented.exp();
  DiscreteDynamics out;
  out.ad = e.topLeftCorner(nx, nx);
  out.bd = e.topRightCorner(nx, nu);
  out.dt = dt;
  return out;
}

std::string ToString(DynamicsKind kind) {
  switch (kind) {
    case DynamicsKind::kSingleIntegrator:
      return "single_integrator";
    case DynamicsKind::kDoubleIntegrator:
      return "double_integrator";
    case DynamicsKind::kGeneralLti:
      return "lti";
  }
  return "unknown";
}

}  // namespace trackcover::sim
