// Track coverage (docs/coverage.md): precomputation, the fast J + gradient for n = 20, 100,
// 1000 sensors over K = 500 times, one exact P_d + gradient, brute-force sampling at the same
// 1% accuracy, and a particle belief's predictive (docs/belief.md). Run: build/bin/bench_coverage
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/coverage_field.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/scenario_loader.hpp"
#include "trackcover/sim/target_belief.hpp"

using namespace trackcover;

namespace {

using Clock = std::chrono::steady_clock;

// The machine is shared: short repetitions and their minimum show the uncontended cost.
double Min(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

const sim::Scenario& Paper() {
  static const sim::Scenario scenario =
      sim::LoadScenarioFile(std::string(TRACKCOVER_SOURCE_DIR) + "/scenarios/paper_fig5.yaml");
  return scenario;
}

std::vector<double> WorldTimes() {
  const sim::Scenario& s = Paper();
  std::vector<double> times;
  for (int k = 1; k <= s.NumSteps(); ++k) times.push_back(s.TimeAt(k));  // K = 500
  return times;
}

const sim::CoverageModel& Model() {
  static const sim::CoverageModel model = sim::CoverageModel::Build(Paper());
  return model;
}

const sim::FastCoverage& Fast() {
  static const sim::FastCoverage fast(Model(), WorldTimes(), 1);
  return fast;
}

// Sensors that follow sampled target tracks at ~10 m: their disks overlap the mass, as a
// planner's would, rather than idling in empty space.
sim::NetworkPositions Network(int n, const std::vector<double>& times) {
  std::mt19937_64 rng = sim::MakeStream(5, sim::kStreamSampling);
  sim::NetworkPositions positions(times.size(), std::vector<Eigen::Vector2d>(n));
  for (int i = 0; i < n; ++i) {
    const sim::TargetTrack track = sim::SampleTrack(Paper().targets[0].model, rng);
    for (std::size_t k = 0; k < times.size(); ++k) {
      positions[k][i] =
          track.PositionAt(times[k]) +
          Eigen::Vector2d(10.0 * sim::StandardNormal(rng), 10.0 * sim::StandardNormal(rng));
    }
  }
  return positions;
}

void BM_Precompute(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::vector<double> times = WorldTimes();
  double build = 0.0;
  double fast = 0.0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const sim::CoverageModel model = sim::CoverageModel::Build(Paper());
    const sim::FastCoverage coverage(model, times, threads);
    build += model.PrecomputeSeconds();
    fast += coverage.PrecomputeSeconds();
    bytes = coverage.MemoryBytes();
    benchmark::DoNotOptimize(coverage.NumTimes());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["beliefs_s"] = build / n;
  state.counters["marginals_s"] = fast / n;
  state.counters["total_s"] = (build + fast) / n;
  state.counters["memory_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_Precompute)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(4)
    ->ComputeStatistics("min", Min);

void BM_FastObjective(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const sim::FastCoverage& fast = Fast();
  const sim::NetworkPositions positions = Network(n, fast.Times());
  const std::vector<double> radii(n, Paper().sensors.front().fov_radius);
  sim::NetworkPositions grad;
  double j = 0.0;
  for (auto _ : state) {
    j = fast.Objective(positions, radii, &grad);
    benchmark::DoNotOptimize(grad.data());
  }
  state.counters["J"] = j;
  state.counters["ns_per_Pd"] = benchmark::Counter(
      static_cast<double>(n) * fast.NumTimes(),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FastObjective)
    ->Arg(20)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10)
    ->Repetitions(15)
    ->ComputeStatistics("min", Min);
BENCHMARK(BM_FastObjective)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->Repetitions(5)
    ->ComputeStatistics("min", Min);

// The same sums through the coverage field of r = 5 m (planners' P_d: one bicubic look-up per
// sensor and time); its tables are built once, outside the timing, and reported.
void BM_FieldObjective(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const sim::FastCoverage& fast = Fast();
  const double r = Paper().sensors.front().fov_radius;
  const sim::CoverageField field(fast, r, 1);
  const sim::NetworkPositions positions = Network(n, fast.Times());
  double j = 0.0;
  for (auto _ : state) {
    double total = 0.0;
    for (int k = 0; k < fast.NumTimes(); ++k) {
      for (int i = 0; i < n; ++i) {
        Eigen::Vector2d g;
        total += field.Pd(k, positions[k][i], &g);
        benchmark::DoNotOptimize(g);
      }
    }
    j = total / fast.NumTimes();
  }
  state.counters["J"] = j;
  state.counters["ns_per_Pd"] = benchmark::Counter(
      static_cast<double>(n) * fast.NumTimes(),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["build_s"] = field.PrecomputeSeconds();
  state.counters["memory_MB"] = static_cast<double>(field.MemoryBytes()) / 1e6;
}
BENCHMARK(BM_FieldObjective)
    ->Arg(20)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10)
    ->Repetitions(15)
    ->ComputeStatistics("min", Min);

// One P_d with its gradient at the default grid, cycling over points in all five intervals
// (r = 5 m as in Fig. 5, and r = 15 m).
void BM_ExactPd(benchmark::State& state) {
  const double r = static_cast<double>(state.range(0));
  const sim::CoverageModel& model = Model();
  const std::vector<double> times = {2.0, 6.0, 9.5, 13.0, 18.0, 24.0, 28.0, 33.0, 37.0, 44.0, 49.0};
  const sim::NetworkPositions positions = Network(1, times);
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::Vector2d g;
    benchmark::DoNotOptimize(model.ExactPd(times[k], positions[k][0], r, &g));
    benchmark::DoNotOptimize(g.data());
    k = (k + 1) % times.size();
  }
}
BENCHMARK(BM_ExactPd)
    ->Arg(5)
    ->Arg(15)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(110)
    ->Repetitions(10)
    ->ComputeStatistics("min", Min);

// Equal accuracy: sampling needs N = (1 - p) / (p 0.01^2) tracks for a 1% standard error.
// Exact, fast and a batch of sampled tracks are timed in the same loop, so the ratios hold
// even on a noisy machine.
void BM_SamplingAtEqualAccuracy(benchmark::State& state) {
  const sim::CoverageModel& model = Model();
  const sim::FastCoverage& fast = Fast();
  const int k = 249;  // t = 25 s
  const double t = fast.Times()[k];
  const Eigen::Vector2d s = Network(1, fast.Times())[k][0];
  const double r = 5.0;
  constexpr int kExact = 5;
  constexpr int kFast = 2000;
  constexpr int kTracks = 20000;
  std::mt19937_64 rng = sim::MakeStream(6, sim::kStreamSampling);
  double exact_s = 0.0, fast_s = 0.0, sample_s = 0.0, p = 0.0;
  for (auto _ : state) {
    Eigen::Vector2d g;
    const auto a = Clock::now();
    for (int i = 0; i < kExact; ++i) p = model.ExactPd(t, s, r, &g);
    const auto b = Clock::now();
    for (int i = 0; i < kFast; ++i) benchmark::DoNotOptimize(fast.Pd(k, s, r, &g));
    const auto c = Clock::now();
    int hits = 0;
    for (int i = 0; i < kTracks; ++i) {
      hits += (sim::SampleTrack(Paper().targets[0].model, rng).PositionAt(t) - s).norm() <= r;
    }
    benchmark::DoNotOptimize(hits);
    const auto d = Clock::now();
    exact_s += std::chrono::duration<double>(b - a).count() / kExact;
    fast_s += std::chrono::duration<double>(c - b).count() / kFast;
    sample_s += std::chrono::duration<double>(d - c).count() / kTracks;
  }
  const double n = static_cast<double>(state.iterations());
  const double tracks = (1.0 - p) / (p * 1e-4);
  const double sampling_s = sample_s / n * tracks;
  state.counters["p"] = p;
  state.counters["tracks_for_1pct"] = tracks;
  state.counters["sampling_ms"] = 1e3 * sampling_s;
  state.counters["exact_us"] = 1e6 * exact_s / n;
  state.counters["fast_ns"] = 1e9 * fast_s / n;
  state.counters["sampling_over_exact"] = sampling_s / (exact_s / n);
  state.counters["sampling_over_fast"] = sampling_s / (fast_s / n);
}
BENCHMARK(BM_SamplingAtEqualAccuracy)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10)
    ->Repetitions(3)
    ->ComputeStatistics("min", Min);

}  // namespace

// A replan's coverage: the predictive of N particles at K = 100 times over the next 40 s, on
// the belief grid coarsened `coarsening` times, and the CoverageField of the FoV radius on it.
void BM_PredictiveCoverage(benchmark::State& state) {
  const int coarsening = static_cast<int>(state.range(0));
  const int particles = static_cast<int>(state.range(1));
  sim::BeliefSettings settings;
  settings.particles = particles;
  const sim::TargetModel& model = Paper().targets[0].model;
  sim::TargetBelief belief(model, settings, sim::MakeStream(1, sim::kStreamBelief));
  belief.PredictTo(10.0);
  const std::vector<sim::TargetBelief> beliefs = {belief};
  sim::GridGeometry grid = Model().Grid();
  grid.cell *= coarsening;
  grid.nx = (grid.nx - 1) / coarsening + 1;
  grid.ny = (grid.ny - 1) / coarsening + 1;
  std::vector<double> times;
  for (int k = 1; k <= 100; ++k) times.push_back(10.0 + 0.4 * k);
  const double r = Paper().sensors.front().fov_radius;
  std::vector<double> predictive_s, field_s;
  for (auto _ : state) {
    const auto start = Clock::now();
    const sim::FastCoverage coverage = sim::PredictiveCoverage(beliefs, grid, times, 3, 1);
    const auto mid = Clock::now();
    const sim::CoverageField field(coverage, r, 1);
    predictive_s.push_back(std::chrono::duration<double>(mid - start).count());
    field_s.push_back(std::chrono::duration<double>(Clock::now() - mid).count());
    benchmark::DoNotOptimize(field.NumTimes());
  }
  state.counters["predictive_ms"] = 1e3 * Min(predictive_s);
  state.counters["field_ms"] = 1e3 * Min(field_s);
}
BENCHMARK(BM_PredictiveCoverage)
    ->Args({1, 2000})
    ->Args({2, 2000})
    ->Args({4, 2000})
    ->Args({2, 10000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

BENCHMARK_MAIN();
