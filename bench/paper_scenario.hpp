#pragma once
// The benchmarks' paper_fig5 model with n sensors of its kind (the planner benchmarks time one
// model at several sizes).
#include <string>

#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::bench {

inline sim::Scenario PaperScenario(int n) {
  sim::Scenario s =
      sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/paper_fig5.yaml");
  const sim::SensorSpec sensor = s.sensors.front();
  s.sensors.clear();
  for (int i = 0; i < n; ++i) s.sensors.push_back(sensor);
  return s;
}

}  // namespace trackcover::bench
