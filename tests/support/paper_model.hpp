#pragma once
// Table I of the paper built in code, so model tests do not depend on the YAML loader.
#include <numbers>

#include "trackcover/sim/target_model.hpp"

namespace trackcover::testing {

inline sim::TargetModel PaperTableOneModel() {
  using sim::ScalarDistribution;
  constexpr double pi = std::numbers::pi;
  sim::TargetModel model;
  model.initial_mean = {20.0, 180.0};
  model.initial_covariance = Eigen::Matrix2d::Identity() * 10.0;
  const double headings[5][2] = {{-pi / 3, -pi / 6},
                                 {-pi / 16, pi / 16},
                                 {pi / 2, 2 * pi / 3},
                                 {-pi / 2, -pi / 3},
                                 {-pi / 8, pi / 8}};
  const double speeds[5][2] = {{13, 16}, {18, 22}, {11, 14}, {21, 26}, {10, 14}};
  for (int j = 0; j < 5; ++j) {
    sim::ManeuverInterval interval;
    interval.start = 10.0 * j;
    interval.end = 10.0 * (j + 1);
    interval.heading = ScalarDistribution::Uniform(headings[j][0], headings[j][1]);
    interval.speed = ScalarDistribution::Uniform(speeds[j][0], speeds[j][1]);
    model.intervals.push_back(interval);
  }
  return model;
}

}  // namespace trackcover::testing
