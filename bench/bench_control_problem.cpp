// One evaluation of Phi and its costate gradient (the work of one VIM iteration) on the
// paper_fig5 model, n = 20, for K = 50 .. 500 control intervals: the running-sum costate makes
// it O(n K), so time per K must stay flat (the paper's nested integrals would be O(n K^2)).
// Run: build/bin/bench_control_problem (docs/vim.md).
#include <benchmark/benchmark.h>

#include <string>

#include "optimal_control/control_problem.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;

namespace {

void BM_PhiAndGradient(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  sim::Scenario scenario =
      sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/paper_fig5.yaml");
  const planners::PlanningContext context(scenario);
  std::vector<Eigen::VectorXd> starts;
  for (const Eigen::Vector2d& p : sim::InitialPositions(scenario, 1)) starts.push_back(p);
  const planners::ControlProblem problem(context, scenario, starts, steps, 0, steps, 1e-4,
                                         scenario.NumSteps() / steps);
  // Every sensor heads for the belief's start at full speed: a plan with coverage and contacts.
  planners::ControlPlan u(steps, std::vector<Eigen::Vector2d>(scenario.NumSensors()));
  for (int i = 0; i < scenario.NumSensors(); ++i) {
    const Eigen::Vector2d towards =
        (scenario.targets[0].model.initial_mean - starts[i]).normalized();
    for (auto& row : u) row[i] = towards;
  }
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 1e-3;
  multipliers.margin = 0.01;
  planners::ControlPlan grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.Evaluate(u, multipliers, &grad));
  }
  // Seconds per control interval: flat in K for an O(n K) iteration.
  state.counters["per_K"] = benchmark::Counter(
      steps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_PhiAndGradient)->Arg(50)->Arg(100)->Arg(250)->Arg(500)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
