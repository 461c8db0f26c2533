// tc.montecarlo: Section V's evaluation in memory (no journal or folder): every condition on
// the worker pool, then summary.json's dict and the per-time curves as arrays. The numbers are
// the same as `trackcover montecarlo`'s for the same scenario, planners, N, M and seed.
#include <algorithm>
#include <chrono>

#include "bindings.hpp"
#include "trackcover/eval/condition_pool.hpp"
#include "trackcover/eval/outputs.hpp"
#include "trackcover/eval/run.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::python {
namespace {

py::array_t<double> Array(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::dict MonteCarlo(const sim::Scenario& base, const std::vector<std::string>& planner_names,
                    int initial_conditions, int targets, int threads,
                    std::optional<std::uint64_t> seed, const py::list& python_planners) {
  if (initial_conditions < 1) throw sim::InputError("initial_conditions must be >= 1");
  if (targets < 1) throw sim::InputError("targets must be >= 1");
  if (threads < 0) throw sim::InputError("threads must be >= 0 (0: all cores)");
  if (planner_names.empty()) throw sim::InputError("planners: name at least one planner");
  sim::Scenario scenario = base;
  if (seed) scenario.seed = *seed;
  const planners::PlannerRegistry registry = MakeRegistry(python_planners);
  std::string joined;
  for (const std::string& name : planner_names) joined += (joined.empty() ? "" : ",") + name;
  eval::JournalHeader header;
  header.scenario_name = scenario.name;
  header.spec.planners = eval::ParsePlannerList(joined, registry, "planners");
  header.spec.num_conditions = initial_conditions;
  header.spec.num_targets = targets;
  header.spec.targets_per_mission = scenario.NumTargets();
  header.spec.base_seed = scenario.seed;
  header.conditions = eval::ParseConditionList("", initial_conditions);
  header.num_steps = scenario.NumSteps();
  planners::PreflightOptions preflight;
  preflight.threads = threads;
  preflight.threads_option = "threads";
  for (const std::string& name : header.spec.planners) {  // the checks `validate` makes
    planners::CheckBeforeWork(registry, eval::ConditionScenario(scenario, name, scenario.seed),
                              preflight);
  }
  eval::CheckMonteCarloSize(scenario, header, threads);

  std::vector<eval::ConditionOutcome> outcomes;
  std::vector<eval::PlannerSummary> summaries;
  eval::MonteCarloTiming timing;
  std::string summary_text;
  {
    py::gil_scoped_release release;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    timing.threads = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    timing.evaluated = initial_conditions;
    const planners::PlanningContext context(scenario, timing.threads);
    context.WorldStepCoverage();  // once, before the workers start
    timing.precompute_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    {
      eval::ConditionPool pool(context, registry, header.spec, header.conditions, timing.threads);
      while (!pool.Exhausted()) {
        if (auto outcome = pool.Next(std::chrono::milliseconds(200))) {
          outcomes.push_back(std::move(*outcome));
        }
      }
    }
    std::sort(outcomes.begin(), outcomes.end(),
              [](const auto& a, const auto& b) { return a.condition < b.condition; });
    summaries = eval::Summarise(header.spec, header.num_steps, outcomes);
    eval::AddGroupReports(scenario, header.spec, outcomes, summaries);
    timing.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    summary_text = eval::SummaryJson(scenario, header, summaries, outcomes, timing);
  }

  py::dict curves;
  for (const eval::PlannerSummary& s : summaries) {
    py::dict c;
    c["analytic_mean"] = Array(s.analytic.mean);
    c["analytic_sd"] = Array(s.analytic.sd);
    c["inside_mean"] = Array(s.instant.mean);
    c["inside_sd"] = Array(s.instant.sd);
    c["detected_mean"] = Array(s.track_detection.mean);
    c["detected_sd"] = Array(s.track_detection.sd);
    c["overcount_mean"] = Array(s.overcount.mean);
    curves[py::str(s.planner)] = c;
  }
  py::dict per_condition;
  for (std::size_t p = 0; p < header.spec.planners.size(); ++p) {
    std::vector<double> objective, violation;
    for (const eval::ConditionOutcome& c : outcomes) {
      objective.push_back(c.planners[p].objective);
      violation.push_back(c.planners[p].max_separation_violation);
    }
    py::dict d;
    d["objective"] = Array(objective);
    d["max_separation_violation"] = Array(violation);
    per_condition[py::str(header.spec.planners[p])] = d;
  }
  std::vector<double> times;
  for (int k = 1; k <= scenario.NumSteps(); ++k) times.push_back(scenario.TimeAt(k));
  py::dict result;
  result["summary"] = py::module_::import("json").attr("loads")(summary_text);
  result["times"] = Array(times);
  result["curves"] = curves;
  result["per_condition"] = per_condition;
  return result;
}

}  // namespace

void BindMonteCarlo(py::module_& m) {
  m.def("_montecarlo", &MonteCarlo, py::arg("scenario"), py::arg("planners"),
        py::arg("initial_conditions"), py::arg("targets"), py::arg("threads"), py::arg("seed"),
        py::arg("python_planners"));
}

}  // namespace trackcover::python
