#pragma once
// Shared by the optimal-control white-box tests (test_control_problem.cpp,
// test_vim_optimizer.cpp): a small problem with every term of Phi active, and the sensors'
// initial states as a ControlProblem takes them.
#include <Eigen/Core>
#include <vector>

#include "planner_test_support.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners::testing {

// Three sensors on a still target's mass over 1.2 s (12 world steps), FoVs overlapping: P_d,
// control cost and separation all count.
inline sim::Scenario HuddleScenario() {
  sim::Scenario s = StillTargetScenario({100.0, 100.0}, 4.0, 0.05, 1.2);
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(94, 100), Eigen::Vector2d(103, 104), Eigen::Vector2d(101, 95)}) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = sim::VehicleDynamics::DoubleIntegrator(4.0, 0.5);
    sensor.initial_position = p;
    s.sensors.push_back(sensor);
  }
  return s;
}

inline std::vector<Eigen::VectorXd> InitialStates(const sim::Scenario& s) {
  std::vector<Eigen::VectorXd> starts;
  for (const sim::SensorSpec& sensor : s.sensors) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(sensor.dynamics.StateDim());
    x.head<2>() = *sensor.initial_position;
    starts.push_back(x);
  }
  return starts;
}

}  // namespace trackcover::planners::testing
