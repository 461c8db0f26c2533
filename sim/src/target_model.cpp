#include "trackcover/sim/target_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "trackcover/sim/random.hpp"

namespace trackcover::sim {

int TargetModel::IntervalAt(double t) const {
  const int m = static_cast<int>(intervals.size());
  for (int j = 0; j < m; ++j) {
    if (t <= intervals[j].end) return j;
  }
  return m - 1;
}

Eigen::Vector2d TargetTrack::PositionAt(double t) const {
  const int m = static_cast<int>(headings.size());
  // (t_j, t_{j+1}] semantics; times outside the horizon are clamped to its ends.
  int j = 0;
  while (j < m - 1 && t > times[j + 1]) ++j;
  const double tau = std::clamp(t - times[j], 0.0, times[j + 1] - times[j]);
  return waypoints[j] +
         speeds[j] * tau * Eigen::Vector2d(std::cos(headings[j]), std::sin(headings[j]));
}

TargetTrack SampleTrack(const TargetModel& model, std::mt19937_64& rng) {
  TargetTrack track;
  const int m = static_cast<int>(model.intervals.size());
  const Eigen::Matrix2d l = model.initial_covariance.llt().matrixL();
  Eigen::Vector2d z;
  z.x() = StandardNormal(rng);
  z.y() = StandardNormal(rng);
  Eigen::Vector2d x = model.initial_mean + l * z;
  track.times.reserve(m + 1);
  track.waypoints.reserve(m + 1);
  track.times.push_back(model.intervals.front().start);
  track.waypoints.push_back(x);
  for (const ManeuverInterval& interval : model.intervals) {
    const double heading = interval.heading.Sample(rng);
    const double speed = interval.speed.Sample(rng);
    x += speed * interval.Duration() * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    track.headings.push_back(heading);
    track.speeds.push_back(speed);
    track.times.push_back(interval.end);
    track.waypoints.push_back(x);
  }
  return track;
}

}  // namespace trackcover::sim
