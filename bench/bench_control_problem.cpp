// One evaluation of Phi and its costate gradient (the work of one VIM iteration) on the
// paper_fig5 model: n = 20 for K = 50 .. 500 control intervals, and K = 100 for n = 50 .. 5000
// sensors. The running-sum costate and the near-pair search make it O(n K) plus a term per near
// pair (`pair_rows`), so time per K must stay flat, and per n K wherever the near pairs per
// sensor do (the paper's nested integrals would be O(n K^2), all pairs O(n^2 K)). In the fixed
// region the pairs grow as n^2 (docs/benchmarks.md, "Scale, third pass").
// Run: build/bin/bench_control_problem (docs/vim.md, docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "optimal_control/control_problem.hpp"
#include "paper_scenario.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;

namespace {

// The (separation time, pair) entries an evaluation weighs: pairs within r_i + r_l + margin,
// counted by 2r-wide cells here (an independent count of what the problem's search finds). In a
// region of fixed size they grow as n^2: the part of the cost that is not O(n K).
long long NearPairRows(const sim::NetworkPositions& rows, const std::vector<double>& radii,
                       double margin) {
  const double reach = 2.0 * *std::max_element(radii.begin(), radii.end()) + margin;
  long long count = 0;
  std::map<std::pair<long long, long long>, std::vector<int>> cells;
  for (const std::vector<Eigen::Vector2d>& row : rows) {
    cells.clear();
    const auto cell_of = [&](const Eigen::Vector2d& p) {
      return std::pair(static_cast<long long>(std::floor(p.x() / reach)),
                       static_cast<long long>(std::floor(p.y() / reach)));
    };
    for (int i = 0; i < static_cast<int>(row.size()); ++i) cells[cell_of(row[i])].push_back(i);
    for (int i = 0; i < static_cast<int>(row.size()); ++i) {
      const auto [cx, cy] = cell_of(row[i]);
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
          const auto found = cells.find({cx + dx, cy + dy});
          if (found == cells.end()) continue;
          for (const int l : found->second) {
            const double full = radii[i] + radii[l] + margin;
            if (l > i && (row[i] - row[l]).squaredNorm() < full * full) ++count;
          }
        }
      }
    }
  }
  return count;
}

// One evaluation per iteration at seed 1's starts. converge: every sensor heads for the
// belief's start at full speed (a plan with coverage and contacts, whose sensors all end up
// near one another); otherwise u = 0 (the sensors hold their uniform starts, each with as many
// near partners as the density gives). Counters: `per` the CPU time over `per_units`,
// `pair_rows` NearPairRows of the plan.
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
  state.counters["pair_rows"] = static_cast<double>(
      NearPairRows(problem.FineRollout(u), problem.Radii(), multipliers.margin));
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
