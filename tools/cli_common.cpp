#include "cli_common.hpp"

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

std::string SafeNamePart(const std::string& text, std::size_t max_bytes) {
  std::string out = text.substr(0, max_bytes);
  for (char& c : out) {
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    if (!kept) c = '_';
  }
  for (char& c : out) {  // no hidden folder, and never "." or ".."
    if (c != '.') break;
    c = '_';
  }
  return out.empty() ? "_" : out;
}

std::filesystem::path DefaultOutputFolder(OutputKind kind, const sim::Scenario& scenario) {
  // The longest folder, plan_NAME_PLANNER_seedS, is 5 + 128 + 1 + 64 + 5 + 20 = 223 bytes.
  const std::string name = SafeNamePart(scenario.name, 128);
  const std::string run = name + "_" + SafeNamePart(scenario.planner.name, 64) + "_seed" +
                          std::to_string(scenario.seed);
  const std::filesystem::path base("out");
  switch (kind) {
    case OutputKind::kRun:
      return base / run;
    case OutputKind::kPlan:
      return base / ("plan_" + run);
    case OutputKind::kFigure:
      return base / (run + "_figures");
    case OutputKind::kMonteCarlo:
      return base / (name + "_montecarlo");
  }
  throw std::logic_error("unknown output kind");
}

std::filesystem::path OutputFolder(const std::string& given, OutputKind kind,
                                   const sim::Scenario& scenario) {
  return given.empty() ? DefaultOutputFolder(kind, scenario) : std::filesystem::path(given);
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
