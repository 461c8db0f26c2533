#include "closed_loop/predictive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_belief.hpp"

namespace trackcover::planners {

std::uint64_t PredictiveSeed(std::uint64_t scenario_seed, int step) {
  std::mt19937_64 stream =
      sim::MakeStream(scenario_seed, sim::kStreamReplan, static_cast<std::uint64_t>(step));
  return stream();
}

sim::GridGeometry PredictiveGrid(const sim::Scenario& scenario, const sim::GridGeometry& belief,
                                 double cell) {
  if (cell <= 0.0) {
    double r_min = std::numeric_limits<double>::infinity();
    for (const sim::SensorSpec& sensor : scenario.sensors)
      r_min = std::min(r_min, sensor.fov_radius);
    cell = r_min / kPredictiveCellsPerRadius;
  }
  sim::GridGeometry coarse = belief;
  coarse.cell = std::max(cell, belief.cell);
  const auto nodes = [&](int fine) {
    return static_cast<int>(std::ceil((fine - 1) * belief.cell / coarse.cell - 1e-9)) + 1;
  };
  coarse.nx = nodes(belief.nx);
  coarse.ny = nodes(belief.ny);
  return coarse;
}

std::vector<double> StepTimes(const sim::Scenario& scenario, int from_step, int stride, int count) {
  const int last = scenario.NumSteps();
  std::vector<double> times;
  times.reserve(count);
  for (int j = 1; j <= count; ++j) {
    times.push_back(std::min(scenario.tf, scenario.TimeAt(std::min(last, from_step + j * stride))));
  }
  return times;
}

sim::FastCoverage ObservedPredictive(const sim::Observation& observation,
                                     const sim::GridGeometry& grid, std::vector<double> times,
                                     std::uint64_t scenario_seed,
                                     std::span<const std::vector<sim::Look>> planned_looks) {
  if (observation.beliefs.empty()) {
    throw std::logic_error(
        "a closed-loop planner was flown without a belief (the world keeps one only for "
        "planners whose UsesBelief() is true)");
  }
  return sim::PredictiveCoverage(observation.beliefs, grid, std::move(times),
                                 PredictiveSeed(scenario_seed, observation.step), 1, planned_looks);
}

}  // namespace trackcover::planners
