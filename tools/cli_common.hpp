#pragma once
// Small pieces the subcommands share: bad-usage errors, scenario loading with overrides, and
// the output-directory policy.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "command_line.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::tools {

// Bad command-line input (exit 2), as opposed to an internal failure (exit 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

sim::Scenario LoadScenarioWithOverrides(const std::string& path,
                                        const ScenarioOverrides& overrides);

// An output directory must be new or empty unless `force`: another run's files are never
// mixed with this one's.
void PrepareOutputDirectory(const std::filesystem::path& dir, bool force);

}  // namespace trackcover::tools
