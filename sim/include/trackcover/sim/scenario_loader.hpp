#pragma once
// Strict YAML -> Scenario: unknown, missing, duplicate or mistyped keys and out-of-range
// values throw ScenarioError naming file, line, column and key path.
#include <string>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

Scenario LoadScenarioFile(const std::string& path);
// `name` stands in for the file name in error messages.
Scenario LoadScenarioText(const std::string& yaml_text, const std::string& name);

}  // namespace trackcover::sim
