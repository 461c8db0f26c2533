#pragma once
// Small pieces the subcommands share: bad-usage errors, scenario loading with overrides, and
// the output-directory policy.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "command_line.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::tools {

// Bad command-line input (exit 2), as opposed to an internal failure (exit 1).
using UsageError = sim::InputError;

using sim::CheckCreatableDirectory;
using sim::CheckOutputDirectory;
using sim::CheckWritableParent;
using sim::PrepareOutputDirectory;

// What a command writes into its output folder, which names its default folder.
enum class OutputKind { kRun, kPlan, kFigure, kMonteCarlo };

// The one rule for default output folders, under out/: out/NAME_PLANNER_seedS (run),
// out/plan_NAME_PLANNER_seedS (plan), out/NAME_PLANNER_seedS_figures (figure) and
// out/NAME_montecarlo (montecarlo).
std::filesystem::path DefaultOutputFolder(OutputKind kind, const sim::Scenario& scenario);
// `given` (an --out value) when set, otherwise the default folder.
std::filesystem::path OutputFolder(const std::string& given, OutputKind kind,
                                   const sim::Scenario& scenario);

sim::Scenario LoadScenarioWithOverrides(const std::string& path,
                                        const ScenarioOverrides& overrides);

// Fails with UsageError when a mission against `targets` tracks would pass the memory limit
// (sim/resources.hpp); `option` names the flag.
void CheckMissionTargets(const sim::Scenario& scenario, double targets, const std::string& option);

}  // namespace trackcover::tools
