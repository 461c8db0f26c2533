#pragma once
// The one place the tests load the paper's Fig. 5 scenario (scenarios/paper_fig5.yaml), and
// any other shipped scenario. The planner, coverage and Monte-Carlo helpers (and the tests
// themselves) build their fixtures from these. Needs TRACKCOVER_SOURCE_DIR (tests/CMakeLists.txt).
#include <string>

#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::testing {

inline constexpr const char* kPaperFig5File = "paper_fig5.yaml";

// The path of a file in scenarios/.
inline std::string ShippedScenarioPath(const std::string& file) {
  return std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/" + file;
}

// A shipped scenario, as the loader reads it.
inline sim::Scenario LoadShippedScenario(const std::string& file) {
  return sim::LoadScenarioFile(ShippedScenarioPath(file));
}

// paper_fig5.yaml as shipped: Table I's target, 20 sensors, 50 s at dt = 0.1 s.
inline sim::Scenario PaperFig5Scenario() {
  return LoadShippedScenario(kPaperFig5File);
}

}  // namespace trackcover::testing
