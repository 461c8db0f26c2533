// `trackcover montecarlo FILE`: Section V's evaluation, through eval::RunMonteCarlo (the
// engine, its journal and outputs; docs/montecarlo.md). This command maps the options onto a
// request, shows progress on a terminal and prints the summary.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "trackcover/eval/run.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::tools {
namespace {

void PrintSummary(const sim::Scenario& scenario, const eval::MonteCarloResult& result,
                  const std::filesystem::path& out) {
  const eval::MonteCarloTiming& timing = result.timing;
  const eval::PhaseSeconds& phases = result.phases;
  const double busy =
      timing.precompute_seconds + phases.plan + phases.fly + phases.metrics + timing.output_seconds;
  auto pct = [busy](double s) { return busy > 0.0 ? 100.0 * s / busy : 0.0; };
  std::fprintf(stderr,
               "montecarlo %s: %zu conditions x %zu planners x %d targets; %d evaluated now in "
               "%.2f s (%.2f conditions/s, %d rank(s) x %d thread(s))\n"
               "  time: precompute %.2f s (%.1f%%), plan %.2f s (%.1f%%), fly %.2f s (%.1f%%), "
               "metrics %.2f s (%.1f%%), output %.2f s (%.1f%%); phases summed over workers\n",
               scenario.name.c_str(), result.header.conditions.size(),
               result.header.spec.planners.size(), result.header.spec.num_targets, timing.evaluated,
               timing.wall_seconds,
               timing.wall_seconds > 0 ? timing.evaluated / timing.wall_seconds : 0.0, timing.ranks,
               timing.threads, timing.precompute_seconds, pct(timing.precompute_seconds),
               phases.plan, pct(phases.plan), phases.fly, pct(phases.fly), phases.metrics,
               pct(phases.metrics), timing.output_seconds, pct(timing.output_seconds));
  for (const eval::PlannerSummary& s : result.summaries) {
    std::printf("%-10s J %.5f ± %.5f   inside-FoV %.5f   detected by Tf %.4f ± %.4f\n",
                s.planner.c_str(), s.objective.mean, s.objective.sd, s.instant_average.mean,
                s.track_detection_final.mean, s.track_detection_final.sd);
  }
  std::printf("montecarlo -> %s\n", out.c_str());
}

}  // namespace

void RunCommand(const MonteCarloOptions& options) {
  ScenarioOverrides overrides;
  overrides.seed = options.seed;
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  eval::MonteCarloRequest request;
  request.scenario = LoadScenarioWithOverrides(options.file, overrides);
  request.scenario_hash = eval::Fnv1a64(sim::ReadScenarioBytes(options.file));
  request.scenario_file = options.file;
  request.planners = eval::ParsePlannerList(options.planners, registry);
  request.loop = eval::ParseLoopMode(options.loop);
  request.num_conditions = options.conditions;
  request.num_targets = options.targets;
  request.conditions = eval::ParseConditionList(options.subset, options.conditions);
  request.conditions_text = options.subset;
  request.out = OutputFolder(options.out, OutputKind::kMonteCarlo, request.scenario);
  request.resume = options.resume;
  request.force = options.force;
  request.plots = !options.no_plots;
  request.threads = options.threads;

  const std::unique_ptr<eval::Transport> transport = eval::MakeTransport();
  ProgressBar progress("montecarlo " + request.scenario.name);
  const eval::MonteCarloResult result = eval::RunMonteCarlo(
      request, registry, *transport, [&](long done, long total) { progress.Update(done, total); });
  if (result.root) PrintSummary(request.scenario, result, request.out);
}

}  // namespace trackcover::tools
