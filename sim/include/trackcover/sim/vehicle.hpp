#pragma once
// LTI sensor vehicles, s' = A s + B u with |u_k| <= 1 per axis, position = first two states.
#include <Eigen/Core>
#include <string>

namespace trackcover::sim {

enum class DynamicsKind { kSingleIntegrator, kDoubleIntegrator, kGeneralLti };

struct VehicleDynamics {
  DynamicsKind kind = DynamicsKind::kSingleIntegrator;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2);      // nx x nx
  Eigen::MatrixXd b = Eigen::MatrixXd::Identity(2, 2);  // nx x 2
  int StateDim() const { return static_cast<int>(a.rows()); }

  static VehicleDynamics SingleIntegrator(double max_speed);
  // State [x, y, vx, vy]; v' = -damping v + max_accel u.
  static VehicleDynamics DoubleIntegrator(double max_accel, double damping);
  static VehicleDynamics General(Eigen::MatrixXd a, Eigen::MatrixXd b);
};

// Exact zero-order-hold discretisation s_{k+1} = Ad s_k + Bd u_k over step dt, through the
// matrix exponential of [[A, B], [0, 0]] dt.
struct DiscreteDynamics {
  Eigen::MatrixXd ad;
  Eigen::MatrixXd bd;
  double dt = 0.0;
};
DiscreteDynamics Discretize(const VehicleDynamics& dynamics, double dt);

std::string ToString(DynamicsKind kind);

}  // namespace trackcover::sim
