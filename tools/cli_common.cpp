#include "cli_common.hpp"

#include <unistd.h>

#include <cstdio>

#include "trackcover/sim/resources.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::tools {

sim::Scenario LoadScenarioWithOverrides(const std::string& path,
                                        const ScenarioOverrides& overrides) {
  sim::Scenario scenario = sim::LoadScenarioFile(path);
  if (overrides.seed) scenario.seed = *overrides.seed;
  if (overrides.planner && *overrides.planner != scenario.planner.name) {
    if (!scenario.planner.params.empty()) {
      std::fprintf(stderr,
                   "note: --planner %s replaces the file's planner '%s'; its parameters are not "
                   "used\n",
                   overrides.planner->c_str(), scenario.planner.name.c_str());
    }
    scenario.planner.name = *overrides.planner;
    scenario.planner.params.clear();
    scenario.planner.where = sim::SourceLocation{"command line", 0, 0};
  }
  for (const std::string& assignment : overrides.params) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw UsageError("--param expects KEY=VALUE, got '" + assignment + "'");
    }
    sim::PlannerParam param{assignment.substr(0, equals), assignment.substr(equals + 1),
                            sim::SourceLocation{"command line (--param)", 0, 0}};
    std::erase_if(scenario.planner.params,
                  [&](const sim::PlannerParam& p) { return p.key == param.key; });
    scenario.planner.params.push_back(std::move(param));
  }
  return scenario;
}

void CheckWritableParent(const std::filesystem::path& path, const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw UsageError(option + " " + path.string() + ": directory " + parent.string() +
                     " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " " + path.string() + ": directory " + parent.string() +
                     " is not writable");
  }
}

void CheckCreatableDirectory(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  // Directories are made with their parents: the nearest existing ancestor must be a writable
  // directory.
  fs::path existing = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw UsageError(option + " " + dir.string() + ": " + existing.string() +
                     " is not a directory");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " " + dir.string() + ": " + existing.string() + " is not writable");
  }
}

void CheckOutputDirectory(const std::filesystem::path& dir, bool force, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    CheckCreatableDirectory(dir, option);
    return;
  }
  if (!fs::is_directory(dir, ec))
    throw UsageError(option + " " + dir.string() + " is not a directory");
  if (!fs::is_empty(dir, ec) && !force) {
    throw UsageError(option + " directory " + dir.string() +
                     " already holds files (another run's?); choose a new one or pass --force");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " directory " + dir.string() + " is not writable");
  }
}

void PrepareOutputDirectory(const std::filesystem::path& dir, bool force,
                            const std::string& option) {
  CheckOutputDirectory(dir, force, option);
  std::filesystem::create_directories(dir);
}

void CheckMissionTargets(const sim::Scenario& scenario, double targets, const std::string& option) {
  const sim::ResourceEstimate r = sim::EstimateResources(scenario, targets);
  if (!(r.mission_bytes + r.belief_bytes <= sim::limits::kMemoryBytes)) {
    throw UsageError(option + " " + sim::DescribeCount(targets) + ": a mission record of " +
                     std::to_string(scenario.NumSteps()) + " steps x " +
                     sim::DescribeCount(targets) + " target tracks needs about " +
                     sim::DescribeBytes(r.mission_bytes) + ", more than the limit of " +
                     sim::DescribeBytes(sim::limits::kMemoryBytes) + ": use fewer");
  }
}

}  // namespace trackcover::tools
