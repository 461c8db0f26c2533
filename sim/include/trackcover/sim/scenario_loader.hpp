#pragma once
// Strict YAML -> Scenario: unknown, missing, duplicate or mistyped keys and out-of-range
// values throw ScenarioError naming file, line, column and key path.
#include <string>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

Scenario LoadScenarioFile(const std::string& path);
// The file's bytes, read through a stream up to limits::kMaxScenarioFileBytes (resources.hpp):
// a larger file, /dev/zero or an endless FIFO is refused (ScenarioError at the file) after
// reading at most one byte past the limit, as is one that cannot be opened or read.
std::string ReadScenarioBytes(const std::string& path);
// `name` stands in for the file name in error messages.
Scenario LoadScenarioText(const std::string& yaml_text, const std::string& name);

}  // namespace trackcover::sim
