#pragma once
// Small pieces the subcommands share: bad-usage errors, scenario loading with overrides, and
// the output-directory policy.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::tools {

// Bad command-line input (exit 2), as opposed to an internal failure (exit 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> planner;
  std::vector<std::string> params;  // KEY=VALUE, applied after the planner override
};

sim::Scenario LoadScenarioWithOverrides(const std::string& path,
                                        const ScenarioOverrides& overrides);

// An output directory must be new or empty unless `force`: another run's files are never
// mixed with this one's.
void PrepareOutputDirectory(const std::filesystem::path& dir, bool force);

}  // namespace trackcover::tools
