#include "optimal_control/belief_replan.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "closed_loop/predictive.hpp"
#include "trackcover/sim/coverage_field.hpp"

namespace trackcover::planners {

ControlProblem PredictiveProblem(const sim::Scenario& scenario, const sim::Observation& observation,
                                 const sim::GridGeometry& grid, int plan_steps, int first, int hold,
                                 double alpha, int window) {
  const int planned = window > 0 ? std::min(window, plan_steps - first) : plan_steps - first;
  const int intervals = (planned + hold - 1) / hold;
  const int world_hold = scenario.NumSteps() / plan_steps;
  const sim::FastCoverage predictive = ObservedPredictive(
      observation, grid, StepTimes(scenario, first * world_hold, hold * world_hold, intervals),
      scenario.seed);
  std::vector<std::pair<double, std::shared_ptr<const sim::CoverageField>>> by_radius;
  std::vector<std::shared_ptr<const sim::CoverageField>> fields;
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    const double r = sensor.fov_radius;
    auto known = std::find_if(by_radius.begin(), by_radius.end(),
                              [&](const auto& entry) { return entry.first == r; });
    if (known == by_radius.end()) {
      by_radius.emplace_back(r, std::make_shared<const sim::CoverageField>(predictive, r));
      known = by_radius.end() - 1;
    }
    fields.push_back(known->second);
  }
  const double plan_dt = (scenario.tf - scenario.t0) / plan_steps;
  return ControlProblem(scenario, observation.vehicle_states, std::move(fields), hold * plan_dt,
                        intervals, alpha, hold * world_hold);
}

ReplannedTail ReplanTail(const sim::Scenario& scenario, const sim::Observation& observation,
                         const sim::GridGeometry& grid, int plan_steps, int first,
                         const BeliefReplan& replan, double alpha, const ControlPlan& tail) {
  const int remaining = plan_steps - first;
  int window = remaining;
  if (replan.horizon > 0.0) {
    const double plan_dt = (scenario.tf - scenario.t0) / plan_steps;
    const int ahead = static_cast<int>(std::ceil(replan.horizon / plan_dt - 1e-9));
    // Whole held controls, so the window's last one ends where the kept tail begins.
    const int held = (ahead + replan.hold - 1) / replan.hold * replan.hold;
    window = std::clamp(held, 1, remaining);
  }
  const ControlProblem problem =
      PredictiveProblem(scenario, observation, grid, plan_steps, first, replan.hold, alpha, window);
  ControlPlan start = BlockMeans(ControlPlan(tail.begin(), tail.begin() + window), replan.hold);
  ReplannedTail replanned;
  replanned.optimised = replan.optimiser(problem, start);
  const SeparationMultipliers none;
  replanned.start_coverage = problem.Evaluate(start, none).coverage;
  replanned.coverage = problem.Evaluate(replanned.optimised.controls, none).coverage;
  const bool keep_start = replanned.coverage < replanned.start_coverage;
  if (keep_start) replanned.coverage = replanned.start_coverage;
  const ControlPlan& flown = keep_start ? start : replanned.optimised.controls;
  replanned.max_violation = problem.MaxViolation(flown);
  replanned.controls = Repeated(flown, replan.hold, window);
  replanned.controls.insert(replanned.controls.end(), tail.begin() + window, tail.end());
  replanned.window = window;
  return replanned;
}

}  // namespace trackcover::planners
