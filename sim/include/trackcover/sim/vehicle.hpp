#pragma once
// LTI sensor vehicles, s' = A s + B u with |u_k| <= 1 per axis, position = first two states.
#include <Eigen/Core>
#include <complex>
#include <optional>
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

// What the loader checks of a model before any vehicle moves (resources.hpp, "Vehicles").
// The growth rate of the state, max Re lambda(A): exp(rate (tf - t0)) is how much the state
// and any disturbance of it can grow over the horizon (0 for the integrators, -damping for a
// damped double integrator's velocity).
double GrowthRate(const VehicleDynamics& dynamics);
// An eigenvalue of A with a positive real part that no input reaches (the Popov-Belevitch-Hautus
// test, rank [A - lambda I, B] < nx to 1e-8 of the scale of A and B), if any: no feedback
// stabilises it, and the Riccati recursion of the planners' discrete LQR diverges along it.
// Without one (and with a finite discretisation), (A_d, B_d) is stabilisable and Q > 0, so
// that recursion converges to a finite gain.
std::optional<std::complex<double>> UnsteerableUnstableMode(const VehicleDynamics& dynamics);
// An upper bound on the position's speed |p'(t)| over t in [0, horizon] for a start at rest at a
// position |p(0)| <= start_radius and any inputs |u_k| <= 1: with C, E the position rows and
// columns, |C A e^{At} E| start_radius + sqrt 2 int_0^t |C A e^{A s} B| ds + sqrt 2 |C B|, on
// 256 samples of the horizon. The single integrator's is sqrt 2 max_speed, the damped double
// integrator's sqrt 2 max_accel (1 - e^{-damping horizon}) / damping. Infinite when the
// model's matrix exponential overflows.
double TopSpeedBound(const VehicleDynamics& dynamics, double horizon, double start_radius);

std::string ToString(DynamicsKind kind);

}  // namespace trackcover::sim
