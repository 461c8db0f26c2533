#pragma once
// Test planners: fixed controls per vehicle, recording what they were shown.
#include <vector>

#include "trackcover/sim/planner.hpp"

namespace trackcover::testing {

class ConstantPlanner : public sim::Planner {
 public:
  explicit ConstantPlanner(std::vector<Eigen::Vector2d> controls)
      : controls_(std::move(controls)) {}
  std::string Name() const override { return "constant"; }
  void Setup(const sim::Scenario&, std::span<const Eigen::VectorXd>) override {}
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    observed_steps.push_back(observation.step);
    observed_times.push_back(observation.time);
    for (std::size_t i = 0; i < controls.size(); ++i) controls[i] = controls_[i];
  }
  std::vector<int> observed_steps;
  std::vector<double> observed_times;

 private:
  std::vector<Eigen::Vector2d> controls_;
};

inline sim::Scenario SmallScenario(int n, double max_speed = 10.0) {
  sim::Scenario s;
  s.name = "small";
  s.region = {0.0, 100.0, 0.0, 50.0};
  s.t0 = 0.0;
  s.tf = 10.0;
  s.time_step = 0.1;
  sim::ManeuverInterval interval;
  interval.start = 0.0;
  interval.end = 10.0;
  interval.heading = sim::ScalarDistribution::Uniform(-0.1, 0.1);
  interval.speed = sim::ScalarDistribution::Uniform(4.0, 6.0);
  s.targets[0].model.initial_mean = {10.0, 25.0};
  s.targets[0].model.initial_covariance = Eigen::Matrix2d::Identity();
  s.targets[0].model.intervals = {interval};
  for (int i = 0; i < n; ++i) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.hull_radius = 0.5;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(max_speed);
    s.sensors.push_back(sensor);
  }
  return s;
}

}  // namespace trackcover::testing
