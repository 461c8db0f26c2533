#include "trackcover/sim/vehicle.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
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

double GrowthRate(const VehicleDynamics& dynamics) {
  switch (dynamics.kind) {
    case DynamicsKind::kSingleIntegrator:
      return 0.0;
    case DynamicsKind::kDoubleIntegrator:
      return std::max(0.0, dynamics.a(2, 2));  // eigenvalues 0 (position) and -damping
    case DynamicsKind::kGeneralLti:
      break;
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(dynamics.a, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return solver.eigenvalues().real().maxCoeff();
}

std::optional<std::complex<double>> UnsteerableUnstableMode(const VehicleDynamics& dynamics) {
  if (dynamics.kind != DynamicsKind::kGeneralLti) return std::nullopt;  // stable or steered
  const Eigen::MatrixXd& a = dynamics.a;
  const int nx = dynamics.StateDim();
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) return std::nullopt;  // GrowthRate refuses it first
  const double scale = std::max(a.norm() + dynamics.b.norm(), std::numeric_limits<double>::min());
  for (const std::complex<double>& lambda : solver.eigenvalues()) {
    if (!(lambda.real() > 0.0)) continue;
    Eigen::MatrixXcd pbh(nx, nx + dynamics.b.cols());
    pbh.leftCols(nx) = a.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(nx, nx);
    pbh.rightCols(dynamics.b.cols()) = dynamics.b.cast<std::complex<double>>();
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pbh);
    if (svd.singularValues().minCoeff() <= 1e-8 * scale) return lambda;
  }
  return std::nullopt;
}

double TopSpeedBound(const VehicleDynamics& dynamics, double horizon, double start_radius) {
  constexpr int kSamples = 256;
  const Eigen::MatrixXd& b = dynamics.b;
  const double input = std::sqrt(2.0);  // |u| for |u_1|, |u_2| <= 1
  auto norm2 = [](const Eigen::Matrix2d& m) {
    return Eigen::JacobiSVD<Eigen::Matrix2d>(m).singularValues()(0);
  };
  const double direct = input * norm2(b.topRows(2));
  if (!(horizon > 0.0)) return direct;
  const double h = horizon / kSamples;
  const Eigen::MatrixXd step = (dynamics.a * h).exp();
  if (!step.allFinite()) return std::numeric_limits<double>::infinity();
  // m = C A e^{A t}, stepped by e^{A h} (2 x nx, so the samples cost nx^2 each).
  Eigen::MatrixXd m = dynamics.a.topRows(2);
  double from_start = norm2(m.leftCols(2));
  double from_input = norm2(m * b);
  double integral = 0.0;
  double best = start_radius * from_start;
  for (int k = 1; k <= kSamples; ++k) {
    m = m * step;
    const double start_k = norm2(m.leftCols(2));
    const double input_k = norm2(m * b);
    integral += h * std::max(from_input, input_k);  // the larger end of each sample interval
    from_input = input_k;
    from_start = start_k;
    best = std::max(best, start_radius * from_start + input * integral);
    if (!std::isfinite(best)) return std::numeric_limits<double>::infinity();
  }
  return best + direct;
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
