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

// The output-directory policy of every command (docs/hardening.md): a directory that holds
// files (another run's?) is refused unless `force` (montecarlo also has --resume, which
// continues its own journal). --force replaces the files the command writes and leaves any
// other file alone.
//
// Checked before any work; touches nothing. `option` names the flag in messages ("--out").
void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option);
// Checks as above and creates the directory with its parents; called only once there is a
// complete record to write, so a refused or failed run leaves nothing behind.
void PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                            const std::string& option = "--out");

// Fails with UsageError unless `path`'s directory exists and is writable (a file to write).
void CheckWritableParent(const std::filesystem::path& path, const std::string& option);
// Fails with UsageError unless `dir` could be made with its parents (a directory to make).
void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option);

// Fails with UsageError when a mission against `targets` tracks would pass the memory limit
// (sim/resources.hpp); `option` names the flag.
void CheckMissionTargets(const sim::Scenario& scenario, double targets, const std::string& option);

}  // namespace trackcover::tools
