#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string_view>
#include <system_error>

namespace trackcover::tools {
namespace {

// Every option that takes a value refuses an empty one: `--out ''` is a mistake, never a
// request for the default.
const CLI::Validator& NonEmpty() {
  static const CLI::Validator validator(
      [](const std::string& value) {
        return value.empty() ? std::string("an empty value is not allowed") : std::string();
      },
      "", "NONEMPTY");
  return validator;
}

CLI::Option* AddValue(CLI::App& cmd, const std::string& name, std::string& text,
                      const std::string& help) {
  return cmd.add_option(name, text, help)->check(NonEmpty());
}

std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 40;  // keep messages one line even for long values
  if (text.size() > kMax) return "'" + std::string(text.substr(0, kMax)) + "...'";
  return "'" + std::string(text) + "'";
}

// Numeric option values are read as strictly as the scenario file's keys (sim/yaml_reader.cpp):
// a decimal integer is an optional '+' and digits only (no sign, space, hex, exponent or
// fraction); a number is what std::from_chars reads as a whole, finite.
std::optional<std::uint64_t> ParseUnsigned(std::string_view text, bool* overflow) {
  *overflow = false;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) *overflow = true;
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

// An option's text, converted once CLI11 has parsed; the conversion returns an error message,
// empty for a good value.
struct Conversion {
  const CLI::App* cmd;
  std::string name;
  std::string text;  // CLI11 writes the value here: the address must stay put
  std::function<std::string(const std::string& name, const std::string& text)> convert;
};

class Conversions {
 public:
  // `--seed` as the file's seed key reads it: a non-negative integer that fits in 64 bits.
  void Seed(CLI::App& cmd, std::optional<std::uint64_t>& out, const std::string& help) {
    Add(cmd, "--seed", "UINT", help, [&out](const std::string& name, const std::string& text) {
      bool overflow = false;
      const auto value = ParseUnsigned(text, &overflow);
      if (!value) {
        return name + ": expected a non-negative integer, as the file's seed key, got " +
               Quote(text) + (overflow ? ", which does not fit in 64 bits" : "");
      }
      out = *value;
      return std::string();
    });
  }
  // An integer in [lo, hi], 0 <= lo; `show_range` puts the range in --help as CLI11 did.
  CLI::Option* Int(CLI::App& cmd, const std::string& name, int& out, int lo, int hi,
                   const std::string& help, bool show_range = true) {
    const std::string type =
        show_range ? "INT:INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]" : "INT";
    return Add(cmd, name, type, help,
               [&out, lo, hi](const std::string& option, const std::string& text) {
                 bool overflow = false;
                 const auto value = ParseUnsigned(text, &overflow);
                 if (!value || *value < static_cast<std::uint64_t>(lo) ||
                     *value > static_cast<std::uint64_t>(hi)) {
                   return option + ": expected an integer in " + std::to_string(lo) + ".." +
                          std::to_string(hi) + ", got " + Quote(text);
                 }
                 out = static_cast<int>(*value);
                 return std::string();
               });
  }
  // A finite number, as the file's numbers read (its range is checked where it is used).
  void Number(CLI::App& cmd, const std::string& name, double& out, const std::string& help) {
    Add(cmd, name, "FLOAT", help, [&out](const std::string& option, const std::string& text) {
      std::string_view digits = text;
      if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
      const bool signed_twice =
          text != digits && !digits.empty() && (digits.front() == '+' || digits.front() == '-');
      double value = 0.0;
      const char* end = digits.data() + digits.size();
      const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
      if (digits.empty() || signed_twice || ec != std::errc() || ptr != end ||
          !std::isfinite(value)) {
        return option + ": expected a finite number, got " + Quote(text);
      }
      out = value;
      return std::string();
    });
  }
  // Converts the options of `cmd` that were given: the first error, or empty.
  std::string Apply(const CLI::App* cmd) const {
    for (const auto& c : conversions_) {
      if (c->cmd != cmd || cmd->count(c->name) == 0) continue;
      std::string error = c->convert(c->name, c->text);
      if (!error.empty()) return error;
    }
    return {};
  }

 private:
  CLI::Option* Add(CLI::App& cmd, const std::string& name, const std::string& type,
                   const std::string& help,
                   std::function<std::string(const std::string&, const std::string&)> convert) {
    conversions_.push_back(
        std::make_unique<Conversion>(Conversion{&cmd, name, std::string(), std::move(convert)}));
    return AddValue(cmd, name, conversions_.back()->text, help)->type_name(type);
  }
  std::vector<std::unique_ptr<Conversion>> conversions_;
};

void AddOverrides(CLI::App& cmd, ScenarioOverrides& overrides, Conversions& conversions,
                  const char* seed_help) {
  cmd.add_option("--planner", overrides.planner, "planner name (overrides the file)")
      ->check(NonEmpty());
  cmd.add_option("--param", overrides.params,
                 "planner parameter KEY=VALUE (repeatable; overrides the file)")
      ->check(NonEmpty());
  conversions.Seed(cmd, overrides.seed, seed_help);
}

CLI::App* AddValidate(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand("validate", "Load and check a scenario file, print a summary");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file")->required();
  cmd->add_option("--planner", o.overrides.planner, "check with this planner instead")
      ->check(NonEmpty());
  cmd->add_option("--param", o.overrides.params, "planner parameter KEY=VALUE (repeatable)")
      ->check(NonEmpty());
  return cmd;
}

CLI::App* AddRun(CLI::App& app, RunOptions& o, Conversions& conversions) {
  auto* cmd = app.add_subcommand("run", "Fly one closed-loop mission and write its record");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides, conversions,
               "seed of initial positions, target tracks and planner randomness");
  AddValue(*cmd, "--out", o.out, "output directory (default out/<scenario>_<planner>_seed<S>)");
  conversions.Int(*cmd, "--targets", o.targets, 1, 1000000,
                  "number of sampled target tracks (default: the scenario's targets)");
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  AddValue(*cmd, "--video", o.video.video, "also render the mission to this H.264 MP4");
  AddValue(*cmd, "--frames", o.video.frames, "also write every frame as PNG into DIR");
  conversions.Number(*cmd, "--fps", o.video.fps, "frames per second of --video/--frames (30)");
  AddValue(*cmd, "--size", o.video.size, "frame size WIDTHxHEIGHT (1280x720)");
  return cmd;
}

CLI::App* AddMonteCarlo(CLI::App& app, MonteCarloOptions& o, Conversions& conversions) {
  auto* cmd = app.add_subcommand(
      "montecarlo",
      "Section V's evaluation: every planner from N random initial conditions against M "
      "sampled target tracks (under mpirun the conditions are split over the ranks)");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file")->required();
  AddValue(*cmd, "--planners", o.planners,
           "comma-separated planner names, or 'all' for every registered planner")
      ->capture_default_str();
  conversions
      .Int(*cmd, "--initial-conditions", o.conditions, 1, 1000000,
           "N: initial conditions; condition c uses seed S + c")
      ->default_str(std::to_string(o.conditions));
  conversions
      .Int(*cmd, "--targets", o.targets, 1, 10000000, "M: sampled target tracks per condition")
      ->default_str(std::to_string(o.targets));
  conversions.Seed(*cmd, o.seed, "base seed S (default: the scenario's seed)");
  AddValue(*cmd, "--conditions", o.subset,
           "evaluate only these condition indices, e.g. 0-9,17 (default: all N)");
  AddValue(*cmd, "--loop", o.loop,
           "open: each planner flown once per condition and measured against the M tracks; "
           "closed: one mission per track, the planner reacting to the sensors' reports "
           "(labelled NAME:closed); both")
      ->capture_default_str()
      ->type_name("open|closed|both");
  conversions.Int(*cmd, "--threads", o.threads, 0, 4096,
                  "worker threads per process (default: the cores, shared among the MPI ranks "
                  "on a node); results do not depend on it");
  AddValue(*cmd, "--out", o.out, "output directory (default out/<scenario>_montecarlo)");
  cmd->add_flag("--resume", o.resume,
                "continue the interrupted run in --out: skip the conditions its journal holds");
  cmd->add_flag("--force", o.force, "start over in an output directory that already holds files");
  cmd->add_flag("--no-plots", o.no_plots, "skip fig7.png and fig8.png (no gnuplot)");
  return cmd;
}

CLI::App* AddPlan(CLI::App& app, PlanOptions& o, Conversions& conversions) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan, fly the plan without a target, write trajectories, controls and plan.json");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides, conversions, "seed of the initial positions");
  AddValue(*cmd, "--out", o.out,
           "output directory (default out/plan_<scenario>_<planner>_seed<S>)");
  conversions.Int(*cmd, "--threads", o.threads, 0, 1024,
                  "threads for the one-off belief precomputation (0: all cores)");
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  return cmd;
}

CLI::App* AddFigure(CLI::App& app, FigureOptions& o, Conversions& conversions) {
  auto* cmd = app.add_subcommand(
      "figure", "Fly one mission and draw the paper's Fig. 4/5 and Fig. 6 style stills (PNG)");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides, conversions,
               "seed of initial positions, target track and planner randomness");
  AddValue(*cmd, "--out", o.out,
           "output directory (default out/<scenario>_<planner>_seed<S>_figures)");
  // Its upper bound is the scenario's sensor count (checked with the scenario).
  conversions.Int(*cmd, "--sensor", o.sensor, 0, std::numeric_limits<int>::max(),
                  "sensor whose controls controls.png shows (0)", false);
  conversions.Int(*cmd, "--width", o.width, 800, 8192,
                  "width of trajectories.png in pixels (2400)");
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  return cmd;
}

CLI::App* AddCoverage(CLI::App& app, CoverageOptions& o) {
  auto* cmd = app.add_subcommand(
      "coverage", "Print P_d and dP_d/ds of one sensor disk as JSON (eq. 14 of the paper)");
  AddValue(*cmd, "FILE", o.file, "scenario YAML file (its target model and grid)")->required();
  AddValue(*cmd, "--time", o.time, "time T in [T0, Tf] (s)")->required()->type_name("T");
  AddValue(*cmd, "--at", o.at, "sensor position (m)")->required()->type_name("X,Y");
  AddValue(*cmd, "--radius", o.radius, "sensor radius (m)")->required()->type_name("R");
  auto* exact = cmd->add_flag("--exact", o.exact, "the cone-integral reference (default)");
  cmd->add_flag("--fast", o.fast, "the fast path the planners use")->excludes(exact);
  return cmd;
}

ParsedCommandLine Refuse(std::string message) {
  ParsedCommandLine parsed;
  parsed.exit_code = 2;
  parsed.err = "error: " + std::move(message) + "\n";
  return parsed;
}

}  // namespace

ParsedCommandLine ParseCommandLine(int argc, const char* const* argv) {
  CLI::App app{
      "trackcover: plan, simulate and evaluate mobile sensor networks that must detect a "
      "maneuvering target (Wei & Ferrari, IEEE TAC 2015)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "trackcover 0.1.0");
  ValidateOptions validate;
  RunOptions run;
  MonteCarloOptions montecarlo;
  PlanOptions plan;
  FigureOptions figure;
  CoverageOptions coverage;
  Conversions conversions;
  const CLI::App* validate_cmd = AddValidate(app, validate);
  const CLI::App* run_cmd = AddRun(app, run, conversions);
  const CLI::App* montecarlo_cmd = AddMonteCarlo(app, montecarlo, conversions);
  const CLI::App* plan_cmd = AddPlan(app, plan, conversions);
  const CLI::App* figure_cmd = AddFigure(app, figure, conversions);
  const CLI::App* coverage_cmd = AddCoverage(app, coverage);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help and --version arrive here too, with code 0
    std::ostringstream out;
    std::ostringstream err;
    ParsedCommandLine parsed;
    parsed.exit_code = app.exit(e, out, err) == 0 ? 0 : 2;
    parsed.out = out.str();
    parsed.err = err.str();
    return parsed;
  }

  for (const CLI::App* cmd : {run_cmd, montecarlo_cmd, plan_cmd, figure_cmd}) {
    if (!cmd->parsed()) continue;
    if (std::string error = conversions.Apply(cmd); !error.empty()) {
      return Refuse(std::move(error));
    }
  }

  ParsedCommandLine parsed;
  if (validate_cmd->parsed()) {
    parsed.command = validate;
  } else if (run_cmd->parsed()) {
    if (!run.video.Wanted() && (run_cmd->count("--fps") > 0 || run_cmd->count("--size") > 0)) {
      return Refuse("--fps and --size need --video or --frames");
    }
    run.video.force = run.force;
    parsed.command = run;
  } else if (montecarlo_cmd->parsed()) {
    if (montecarlo.resume && montecarlo.force) {
      return Refuse("--resume continues a run and --force starts one over: pick one");
    }
    if (montecarlo.loop != "open" && montecarlo.loop != "closed" && montecarlo.loop != "both") {
      return Refuse("--loop: expected open, closed or both, got " + Quote(montecarlo.loop));
    }
    parsed.command = montecarlo;
  } else if (plan_cmd->parsed()) {
    parsed.command = plan;
  } else if (figure_cmd->parsed()) {
    parsed.command = figure;
  } else if (coverage_cmd->parsed()) {
    parsed.command = coverage;
  } else {
    return Refuse("no subcommand given (run with --help)");  // require_subcommand(1)
  }
  return parsed;
}

}  // namespace trackcover::tools
