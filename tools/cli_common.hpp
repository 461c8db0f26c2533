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
// out/NAME_montecarlo (montecarlo). NAME and PLANNER are SafeNamePart(name, 128) and
// SafeNamePart(planner, 64), so the folder is always one component directly under out/,
// within NAME_MAX (255 bytes); ordinary names (paper_fig5) are used as they are.
std::filesystem::path DefaultOutputFolder(OutputKind kind, const sim::Scenario& scenario);
// `text` cut to `max_bytes`, every byte outside [A-Za-z0-9._-] (a '/', a space, each byte of a
// non-ASCII character) replaced by '_', and leading dots by '_': no '/', no hidden folder,
// never "." or "..".
std::string SafeNamePart(const std::string& text, std::size_t max_bytes);
// `given` (an --out value) when set, otherwise the default folder.
std::filesystem::path OutputFolder(const std::string& given, OutputKind kind,
                                   const sim::Scenario& scenario);

sim::Scenario LoadScenarioWithOverrides(const std::string& path,
                                        const ScenarioOverrides& overrides);

// Fails with UsageError when a mission against `targets` tracks would pass the memory limit
// (sim/resources.hpp); `option` names the flag.
void CheckMissionTargets(const sim::Scenario& scenario, double targets, const std::string& option);

}  // namespace trackcover::tools
