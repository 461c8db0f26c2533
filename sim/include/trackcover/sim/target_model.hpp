#pragma once
// The target's Markov motion model (eq. 4-5): Gaussian initial position, then constant
// heading and speed over each known maneuvering interval (t_j, t_{j+1}].
#include <Eigen/Core>
#include <random>
#include <vector>

#include "trackcover/sim/distribution.hpp"

namespace trackcover::sim {

struct ManeuverInterval {
  double start = 0.0;          // t_j
  double end = 0.0;            // t_{j+1}
  ScalarDistribution heading;  // radians, counter-clockwise from +x (eq. 4)
  ScalarDistribution speed;    // m/s, support within [0, inf)
  double Duration() const { return end - start; }
};

struct TargetModel {
  Eigen::Vector2d initial_mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d initial_covariance = Eigen::Matrix2d::Identity();
  std::vector<ManeuverInterval> intervals;  // exact cover of (T0, Tf], in time order

  // Index j of the interval holding time t, with (t_j, t_{j+1}] semantics; t = T0 maps to 0.
  int IntervalAt(double t) const;
};

// One realisation: positions at the maneuvering times and the interval's heading and speed.
struct TargetTrack {
  std::vector<double> times;               // t_1 .. t_{m+1}
  std::vector<Eigen::Vector2d> waypoints;  // x_1 .. x_{m+1}
  std::vector<double> headings;            // theta_1 .. theta_m
  std::vector<double> speeds;              // v_1 .. v_m

  Eigen::Vector2d PositionAt(double t) const;  // exact, piecewise linear in t
};

// A fixed number of draws in a fixed order (x1 via Cholesky, then theta_j, v_j per interval),
// so track k of a stream never depends on the pdf kinds.
TargetTrack SampleTrack(const TargetModel& model, std::mt19937_64& rng);

}  // namespace trackcover::sim
