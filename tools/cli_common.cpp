#include "cli_common.hpp"

#include <cstdio>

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

void PrepareOutputDirectory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw UsageError("--out " + dir.string() + " is not a directory");
    if (!fs::is_empty(dir) && !force) {
      throw UsageError("output directory " + dir.string() +
                       " already holds files (another run's?); choose a new one or pass --force");
    }
  }
  fs::create_directories(dir);
}

}  // namespace trackcover::tools
