// `trackcover plan FILE --planner NAME`: plan only (no target), fly the plan from the initial
// positions and write its trajectories, controls and plan.json. Every planner's J is computed
// the same way, from what it flies (planners::FlyPlan), so the numbers compare.
#include <chrono>
#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "trackcover/eval/plan_report.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/output_files.hpp"

namespace trackcover::tools {
namespace {

// What `plan` writes into its folder.
const std::vector<std::string> kPlanFiles = {"trajectories.csv", "controls.csv", "pd_vs_time.csv",
                                             "plan.json"};

std::string PdCsv(const planners::FlownPlan& flown) {
  std::string out = "step,time,pd_sum\n";
  for (std::size_t k = 0; k < flown.pd_sum.size(); ++k) {
    const std::string step = std::to_string(k + 1);
    out += step + "," + sim::FormatNumber(flown.times[k + 1], "column 'time' (step " + step + ")") +
           "," + sim::FormatNumber(flown.pd_sum[k], "column 'pd_sum' (step " + step + ")") + "\n";
  }
  return out;
}

}  // namespace

void RunCommand(const PlanOptions& options) {
  const sim::Scenario scenario = LoadScenarioWithOverrides(options.file, options.overrides);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  planners::PreflightOptions preflight;
  preflight.threads = options.threads;
  planners::CheckBeforeWork(registry, scenario, preflight);
  const std::filesystem::path out = OutputFolder(options.out, OutputKind::kPlan, scenario);
  CheckOutputDirectory(out, options.force, "--out", kPlanFiles);

  const auto start = std::chrono::steady_clock::now();
  PlanProgressLine progress("plan " + scenario.name + " / " + scenario.planner.name);
  const planners::PlanningContext context(scenario, options.threads, progress.Sink());
  std::unique_ptr<sim::Planner> planner = registry.Create(context);
  const planners::FlownPlan flown = planners::FlyPlan(context, *planner, scenario);
  progress.Finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Every file is built before any is written, so a non-finite value writes nothing.
  const std::string plan_json = sim::BuildOutput(out / "plan.json", [&] {
    return eval::PlanJson(scenario, flown, context.PrecomputeSeconds(), wall);
  });
  const std::string positions = sim::BuildOutput(out / "trajectories.csv", [&] {
    return sim::PerStepTableCsv("step,time,vehicle,x,y", flown.times, flown.positions);
  });
  const std::string controls = sim::BuildOutput(out / "controls.csv", [&] {
    return sim::PerStepTableCsv("step,time,vehicle,ux,uy", flown.times, flown.controls);
  });
  const std::string pd = sim::BuildOutput(out / "pd_vs_time.csv", [&] { return PdCsv(flown); });
  sim::MadeFolders made =
      PrepareOutputDirectory(out, options.force, "--out",
                             {"trajectories.csv", "controls.csv", "pd_vs_time.csv", "plan.json"});
  sim::WriteFileAtomically(out / "trajectories.csv", positions);
  sim::WriteFileAtomically(out / "controls.csv", controls);
  sim::WriteFileAtomically(out / "pd_vs_time.csv", pd);
  sim::WriteFileAtomically(out / "plan.json", plan_json);
  made.Keep();
  const std::string fallback = flown.report.fallback.empty()
                                   ? std::string()
                                   : " (flew its fallback, the " + flown.report.fallback + ")";
  std::printf("%s: J = %.6g%s, %d iterations%s, plan %.3f s, precompute %.3f s -> %s\n",
              scenario.planner.name.c_str(), flown.objective, fallback.c_str(),
              flown.report.iterations, flown.report.converged ? " (converged)" : "",
              flown.report.plan_seconds > 0.0 ? flown.report.plan_seconds : flown.plan_seconds,
              context.PrecomputeSeconds(), out.c_str());
}

}  // namespace trackcover::tools
