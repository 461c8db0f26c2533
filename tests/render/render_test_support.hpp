#pragma once
// Small fixtures shared by the render tests: a hand-made mission record and pixel helpers.
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>

#include "trackcover/render/color.hpp"
#include "trackcover/render/image.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::render::testing {

inline sim::Scenario SmallScenario(int sensors = 2) {
  sim::Scenario s;
  s.name = "unit";
  s.region = {0.0, 100.0, 0.0, 60.0};
  s.t0 = 0.0;
  s.tf = 1.0;
  s.time_step = 0.25;
  s.sensors.resize(sensors);
  for (sim::SensorSpec& spec : s.sensors) spec.fov_radius = 8.0;
  return s;
}

// K = 4 steps: vehicle i moves right 5 m a step from (10, 10 + 20 i); the target moves from
// (50, 30) up 2 m a step. Sensor 1 detects at steps 2 and 3; vehicle 0 hits a wall at step 1.
inline sim::MissionRecord SmallRecord(int sensors = 2) {
  sim::MissionRecord r;
  r.planner = "scripted";
  const int steps = 4;
  for (int k = 0; k <= steps; ++k) {
    r.times.push_back(0.25 * k);
    std::vector<Eigen::VectorXd> states;
    for (int i = 0; i < sensors; ++i) {
      Eigen::VectorXd s(2);
      s << 10.0 + 5.0 * k, 10.0 + 20.0 * i;
      states.push_back(s);
    }
    r.vehicle_states.push_back(states);
    r.target_positions.push_back({Eigen::Vector2d(50.0, 30.0 + 2.0 * k)});
    if (k < steps) r.controls.push_back(std::vector<Eigen::Vector2d>(sensors, {0.5, -0.25}));
  }
  r.detections = {{2, 0.5, 1, 0}, {3, 0.75, 0, 0}, {3, 0.75, 1, 0}};
  r.contacts = {{1, 0.25, 0, sim::ContactEvent::kWall}};
  return r;
}

inline float Luma(const Rgba& c) {
  return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
}

inline bool Near(const Rgba& a, const Rgba& b, float tolerance = 3.0f / 255.0f) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

// A fresh directory under the system's temporary one, per test process and name.
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("trackcover_test_render_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace trackcover::render::testing
