// One evaluation of Phi and its costate gradient (the work of one VIM iteration) on the
// paper_fig5 model: n = 20 for K = 50 .. 500 control intervals, and K = 100 for n = 50 .. 5000
// sensors. The running-sum costate and the near-pair search make it O(n K), so time per K, and
// per n K, must stay flat (the paper's nested integrals would be O(n K^2), all pairs O(n^2 K)).
// Run: build/bin/bench_control_problem (docs/vim.md, docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <string>

#include "optimal_control/control_problem.hpp"
#include "paper_scenario.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;

namespace {

// One evaluation per iteration at seed 1's starts. converge: every sensor heads for the
// belief's start at full speed (a plan with coverage and contacts, whose sensors all end up
// near one another); otherwise u = 0 (the sensors hold their uniform starts, each with as many
// near partners as the density gives). Counters: `per` the CPU time over `per_units`.
void TimeEvaluations(benchmark::State& state, const sim::Scenario& scenario, int steps,
                     double per_units, bool converge) {
  const planners::PlanningContext context(scenario);
  std::vector<Eigen::VectorXd> starts;
  for (const Eigen::Vector2d& p : sim::InitialPositions(scenario, 1)) starts.push_back(p);
  const planners::ControlProblem problem(context, scenario, starts, steps, 0, steps, 1e-4,
                                         scenario.NumSteps() / steps);
  planners::ControlPlan u(steps, std::vector<Eigen::Vector2d>(scenario.NumSensors()));
  for (int i = 0; i < scenario.NumSensors(); ++i) {
    const Eigen::Vector2d towards =
        (scenario.targets[0].model.initial_mean - starts[i]).normalized();
    for (auto& row : u) row[i] = converge ? towards : Eigen::Vector2d::Zero();
  }
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 1e-3;
  multipliers.margin = 0.01;
  planners::ControlPlan grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(problem.Evaluate(u, multipliers, &grad));
  }
  state.counters["per"] = benchmark::Counter(
      per_units, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Seconds per control interval: flat in K for an O(n K) iteration.
void BM_PhiAndGradient(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  TimeEvaluations(
      state,
      sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/paper_fig5.yaml"),
      steps, steps, true);
}

// Seconds per sensor-interval (n K, K = 100) with the sensors spread as they start: flat in n
// for an O(n K) iteration.
void BM_PhiAndGradientSensors(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  constexpr int kSteps = 100;
  TimeEvaluations(state, bench::PaperScenario(n), kSteps, static_cast<double>(n) * kSteps, false);
}

}  // namespace

BENCHMARK(BM_PhiAndGradient)->Arg(50)->Arg(100)->Arg(250)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhiAndGradientSensors)
    ->Arg(50)
    ->Arg(200)
    ->Arg(1000)
    ->Arg(5000)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
