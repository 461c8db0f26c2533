#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <sstream>

namespace trackcover::tools {
namespace {

void AddOverrides(CLI::App& cmd, ScenarioOverrides& overrides, const char* seed_help) {
  cmd.add_option("--planner", overrides.planner, "planner name (overrides the file)");
  cmd.add_option("--param", overrides.params,
                 "planner parameter KEY=VALUE (repeatable; overrides the file)");
  cmd.add_option("--seed", overrides.seed, seed_help);
}

CLI::App* AddValidate(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand("validate", "Load and check a scenario file, print a summary");
  cmd->add_option("FILE", o.file, "scenario YAML file")->required();
  cmd->add_option("--planner", o.overrides.planner, "check with this planner instead");
  cmd->add_option("--param", o.overrides.params, "planner parameter KEY=VALUE (repeatable)");
  return cmd;
}

CLI::App* AddRun(CLI::App& app, RunOptions& o) {
  auto* cmd = app.add_subcommand("run", "Fly one closed-loop mission and write its record");
  cmd->add_option("FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides,
               "seed of initial positions, target tracks and planner randomness");
  cmd->add_option("--out", o.out, "output directory (default out/<scenario>_<planner>_seed<S>)");
  cmd->add_option("--targets", o.targets, "number of sampled target tracks")
      ->check(CLI::Range(1, 1000000));
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  cmd->add_option("--video", o.video.video, "also render the mission to this H.264 MP4");
  cmd->add_option("--frames", o.video.frames, "also write every frame as PNG into DIR");
  cmd->add_option("--fps", o.video.fps, "frames per second of --video/--frames (30)");
  cmd->add_option("--size", o.video.size, "frame size WIDTHxHEIGHT (1280x720)");
  return cmd;
}

CLI::App* AddMonteCarlo(CLI::App& app, MonteCarloOptions& o) {
  auto* cmd = app.add_subcommand(
      "montecarlo",
      "Section V's evaluation: every planner from N random initial conditions against M "
      "sampled target tracks (under mpirun the conditions are split over the ranks)");
  cmd->add_option("FILE", o.file, "scenario YAML file")->required();
  cmd->add_option("--planners", o.planners,
                  "comma-separated planner names, or 'all' for every registered planner")
      ->capture_default_str();
  cmd->add_option("--initial-conditions", o.conditions,
                  "N: initial conditions; condition c uses seed S + c")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--targets", o.targets, "M: sampled target tracks per condition")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "base seed S (default: the scenario's seed)");
  cmd->add_option("--conditions", o.subset,
                  "evaluate only these condition indices, e.g. 0-9,17 (default: all N)");
  cmd->add_option("--threads", o.threads,
                  "worker threads per process (default: the cores, shared among the MPI ranks "
                  "on a node); results do not depend on it")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--out", o.out, "output directory (default out/<scenario>_montecarlo)");
  cmd->add_flag("--resume", o.resume,
                "continue the interrupted run in --out: skip the conditions its journal holds");
  cmd->add_flag("--force", o.force, "start over in an output directory that already holds files");
  cmd->add_flag("--no-plots", o.no_plots, "skip fig7.png and fig8.png (no gnuplot)");
  return cmd;
}

CLI::App* AddPlan(CLI::App& app, PlanOptions& o) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan, fly the plan without a target, write trajectories, controls and plan.json");
  cmd->add_option("FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides, "seed of the initial positions");
  cmd->add_option("--out", o.out,
                  "output directory (default out/plan_<scenario>_<planner>_seed<S>)");
  cmd->add_option("--threads", o.threads,
                  "threads for the one-off belief precomputation (0: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  return cmd;
}

CLI::App* AddFigure(CLI::App& app, FigureOptions& o) {
  auto* cmd = app.add_subcommand(
      "figure", "Fly one mission and draw the paper's Fig. 4/5 and Fig. 6 style stills (PNG)");
  cmd->add_option("FILE", o.file, "scenario YAML file")->required();
  AddOverrides(*cmd, o.overrides, "seed of initial positions, target track and planner randomness");
  cmd->add_option("--out", o.out,
                  "output directory (default out/<scenario>_<planner>_seed<S>_figures)");
  cmd->add_option("--sensor", o.sensor, "sensor whose controls controls.png shows (0)");
  cmd->add_option("--width", o.width, "width of trajectories.png in pixels (2400)")
      ->check(CLI::Range(800, 8192));
  cmd->add_flag("--force", o.force, "allow an output directory that already holds files");
  return cmd;
}

CLI::App* AddCoverage(CLI::App& app, CoverageOptions& o) {
  auto* cmd = app.add_subcommand(
      "coverage", "Print P_d and dP_d/ds of one sensor disk as JSON (eq. 14 of the paper)");
  cmd->add_option("FILE", o.file, "scenario YAML file (its target model and grid)")->required();
  cmd->add_option("--time", o.time, "time T in [T0, Tf] (s)")->required()->type_name("T");
  cmd->add_option("--at", o.at, "sensor position (m)")->required()->type_name("X,Y");
  cmd->add_option("--radius", o.radius, "sensor radius (m)")->required()->type_name("R");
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
  const CLI::App* validate_cmd = AddValidate(app, validate);
  const CLI::App* run_cmd = AddRun(app, run);
  const CLI::App* montecarlo_cmd = AddMonteCarlo(app, montecarlo);
  const CLI::App* plan_cmd = AddPlan(app, plan);
  const CLI::App* figure_cmd = AddFigure(app, figure);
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
