#pragma once
// The command line of `trackcover`, parsed without doing any work: one plain options struct per
// subcommand. Parsing reads no file and starts nothing, so the CLI fuzz target
// (tests/fuzz/fuzz_cli.cpp) can call it on any argv; the checks that need the scenario or the
// file system run with the command (commands.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace trackcover::tools {

struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::string> planner;
  std::vector<std::string> params;  // KEY=VALUE, applied after the planner override
};

// `run --video/--frames` (render_cli.hpp checks and renders it).
struct VideoRequest {
  std::string video;   // MP4 path, empty for none
  std::string frames;  // PNG directory, empty for none
  double fps = 30.0;
  std::string size = "1280x720";
  bool force = false;
  bool Wanted() const { return !video.empty() || !frames.empty(); }
};

struct ValidateOptions {
  std::string file;
  ScenarioOverrides overrides;
};

struct RunOptions {
  std::string file;
  ScenarioOverrides overrides;
  std::string out;
  int targets = 0;  // 0: the scenario's targets (Scenario::NumTargets)
  bool force = false;
  VideoRequest video;
};

struct MonteCarloOptions {
  std::string file;
  std::string planners = "all";
  int conditions = 100;
  int targets = 1000;
  std::optional<std::uint64_t> seed;
  std::string subset;
  std::string loop = "open";  // open, closed or both (checked when parsed)
  int threads = 0;
  std::string out;
  bool resume = false;
  bool force = false;
  bool no_plots = false;
};

struct PlanOptions {
  std::string file;
  ScenarioOverrides overrides;
  std::string out;
  bool force = false;
  int threads = 1;
};

struct FigureOptions {
  std::string file;
  ScenarioOverrides overrides;
  std::string out;
  int sensor = 0;
  int width = 2400;
  bool force = false;
};

struct CoverageOptions {
  std::string file;
  std::string time;
  std::string at;
  std::string radius;
  bool exact = false;
  bool fast = false;
};

using Command = std::variant<ValidateOptions, RunOptions, MonteCarloOptions, PlanOptions,
                             FigureOptions, CoverageOptions>;

// Either a command to run, or an exit right away: --help or --version (code 0, text in `out`)
// or a usage error (code 2, message in `err`).
struct ParsedCommandLine {
  std::optional<Command> command;
  int exit_code = 0;
  std::string out;
  std::string err;
};

// Any argv gives a command or an exit code, never an exception: a CLI11 error or a bad option
// combination is a usage error.
ParsedCommandLine ParseCommandLine(int argc, const char* const* argv);

}  // namespace trackcover::tools
