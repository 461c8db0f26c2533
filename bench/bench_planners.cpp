// VIM against the direct method (Ipopt) on the paper_fig5 model: n sensors, K control intervals
// over the 50 s horizon (the world keeps its 500 steps), seed 1's uniform starts, both from the
// same greedy initial guess. Time is the planner's own (Setup), the shared belief
// precomputation apart. Counters: J of the flown plan, iterations, the imposed separation's
// largest violation (m^2). Run: build/bin/bench_planners (README, "VIM and the direct method").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "paper_scenario.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;

namespace {

void RunPlanner(benchmark::State& state, const std::string& name, int vim_threads = 1) {
  const int n = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(state.range(1));
  const sim::Scenario base = bench::PaperScenario(n);
  const planners::PlanningContext context(base);
  context.UniformTimeCoverage(steps);  // precomputation outside the timing
  context.WorldStepCoverage();
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::PlannerEntry& entry = *registry.Find(name);
  sim::Scenario condition = eval::ConditionScenario(base, name, 1);
  // A planner without a time grid of its own (greedy) places on the world's steps.
  if (std::any_of(entry.params.begin(), entry.params.end(),
                  [](const auto& param) { return param.name == "steps"; })) {
    condition.planner.params.push_back({"steps", std::to_string(steps), {"bench", 0, 0}});
  }
  // Ipopt gets 2 minutes in all; stopped, its J is that of its last iterate.
  if (name == "direct") condition.planner.params.push_back({"max_seconds", "120", {"bench", 0, 0}});
  if (vim_threads > 1) {
    condition.planner.params.push_back({"threads", std::to_string(vim_threads), {"bench", 0, 0}});
  }
  for (auto _ : state) {
    auto planner =
        entry.make(context, planners::ValidateParams(name, entry.params, condition.planner.params));
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, condition);
    // A planner without its own account (greedy) is timed by its whole Setup.
    state.SetIterationTime(flown.report.plan_seconds > 0.0 ? flown.report.plan_seconds
                                                           : flown.plan_seconds);
    state.counters["J"] = flown.objective;
    state.counters["iterations"] = flown.report.iterations;
    state.counters["violation_m2"] = flown.report.max_constraint_violation;
    state.counters["converged"] = flown.report.converged ? 1 : 0;
    // 1: the optimiser's plan ended below its start, which is flown (J is the start's); the
    // method's own J is method_J.
    state.counters["fallback"] = flown.report.fallback.empty() ? 0 : 1;
    state.counters["method_J"] = flown.report.optimised_objective.value_or(flown.objective);
  }
}

void BM_Vim(benchmark::State& state) {
  RunPlanner(state, "vim");
}
// Every evaluation split over two threads (VimSettings::threads): the same plans as BM_Vim.
void BM_VimTwoThreads(benchmark::State& state) {
  RunPlanner(state, "vim", 2);
}
// The baseline vim must beat at scale (issue 21: J at least 1.2x greedy's), on the same starts.
void BM_Greedy(benchmark::State& state) {
  RunPlanner(state, "greedy");
}
void BM_Direct(benchmark::State& state) {
  RunPlanner(state, "direct");
}

void Table(benchmark::internal::Benchmark* b) {
  for (int n : {5, 9, 20, 50}) {
    for (int steps : {100, 250, 500}) b->Args({n, steps});
  }
}

}  // namespace

BENCHMARK(BM_Vim)->Apply(Table)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_Direct)->Apply(Table)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
// Scale: VIM alone, on one thread and on two.
BENCHMARK(BM_Vim)
    ->Args({200, 100})
    ->Args({1000, 100})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_VimTwoThreads)
    ->Args({50, 100})
    ->Args({200, 100})
    ->Args({1000, 100})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

BENCHMARK(BM_Greedy)
    ->Args({200, 100})
    ->Args({1000, 100})
    ->Args({5000, 100})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
