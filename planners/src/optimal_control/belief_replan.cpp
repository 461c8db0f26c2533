#include "optimal_control/belief_replan.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "closed_loop/predictive.hpp"
#include "optimal_control/plan_ranking.hpp"
#include "trackcover/sim/coverage_field.hpp"

namespace trackcover::planners {
namespace {

// The held intervals of a re-plan's problem, and the predictive at their ends.
struct PredictiveIntervals {
  int intervals = 0;
  int world_steps = 0;  // per interval
  sim::FastCoverage predictive;
};

PredictiveIntervals Predict(const sim::Scenario& scenario, const sim::Observation& observation,
                            const sim::GridGeometry& grid, int plan_steps, int first, int hold,
                            int window, std::span<const std::vector<sim::Look>> looks = {}) {
  const int planned = window > 0 ? std::min(window, plan_steps - first) : plan_steps - first;
  const int intervals = (planned + hold - 1) / hold;
  const int world_hold = scenario.NumSteps() / plan_steps;
  return {intervals, hold * world_hold,
          ObservedPredictive(observation, grid,
                             StepTimes(scenario, first * world_hold, hold * world_hold, intervals),
                             scenario.seed, looks)};
}

ControlProblem ProblemOn(const sim::Scenario& scenario, const sim::Observation& observation,
                         const PredictiveIntervals& p, int plan_steps, int hold, double alpha) {
  std::vector<std::pair<double, std::shared_ptr<const sim::CoverageField>>> by_radius;
  std::vector<std::shared_ptr<const sim::CoverageField>> fields;
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    const double r = sensor.fov_radius;
    auto known = std::find_if(by_radius.begin(), by_radius.end(),
                              [&](const auto& entry) { return entry.first == r; });
    if (known == by_radius.end()) {
      by_radius.emplace_back(r, std::make_shared<const sim::CoverageField>(p.predictive, r));
      known = by_radius.end() - 1;
    }
    fields.push_back(known->second);
  }
  const double plan_dt = (scenario.tf - scenario.t0) / plan_steps;
  return ControlProblem(scenario, observation.vehicle_states, std::move(fields), hold * plan_dt,
                        p.intervals, alpha, p.world_steps);
}

// Where the plan's FoVs are at the end of each of the problem's intervals, as looks.
std::vector<std::vector<sim::Look>> PlannedLooks(const sim::Scenario& scenario,
                                                 const ControlProblem& problem,
                                                 const ControlPlan& plan) {
  const sim::NetworkPositions rows = problem.FineRollout(plan);
  const int h = problem.SeparationSubsteps();
  std::vector<std::vector<sim::Look>> looks(problem.NumSteps());
  for (int k = 0; k < problem.NumSteps(); ++k) {
    for (int i = 0; i < problem.NumVehicles(); ++i) {
      sim::Look look;
      look.position = rows[static_cast<std::size_t>(k) * h + h - 1][i];
      look.radius = scenario.sensors[i].fov_radius;
      look.detection_probability = scenario.sensors[i].detection_probability;
      looks[k].push_back(look);
    }
  }
  return looks;
}

// Whether some sensor has reported something, a false alarm included: the planner cannot tell
// one from a detection.
bool AnyReport(const sim::Observation& observation) {
  return !observation.detections_so_far.empty() || observation.new_detection;
}

}  // namespace

ControlProblem PredictiveProblem(const sim::Scenario& scenario, const sim::Observation& observation,
                                 const sim::GridGeometry& grid, int plan_steps, int first, int hold,
                                 double alpha, int window) {
  return ProblemOn(scenario, observation,
                   Predict(scenario, observation, grid, plan_steps, first, hold, window),
                   plan_steps, hold, alpha);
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
  const PredictiveIntervals predicted =
      Predict(scenario, observation, grid, plan_steps, first, replan.hold, window);
  const ControlProblem problem =
      ProblemOn(scenario, observation, predicted, plan_steps, replan.hold, alpha);
  const SeparationMultipliers none;
  const bool searching = !AnyReport(observation);

  // One run from `start`: the optimiser's plan, or the start where the predictive rates it
  // higher.
  ReplannedTail replanned;
  ControlPlan flown;
  const auto run_from = [&](ControlPlan start, double start_coverage) {
    replanned.optimised = replan.optimiser(problem, start);
    replanned.start_coverage = start_coverage;
    replanned.coverage = problem.Evaluate(replanned.optimised.controls, none).coverage;
    const bool keep_start = replanned.coverage < start_coverage;
    if (keep_start) replanned.coverage = start_coverage;
    flown = keep_start ? std::move(start) : replanned.optimised.controls;
    replanned.max_violation = problem.MaxViolation(flown);
  };

  ControlPlan tail_start =
      BlockMeans(ControlPlan(tail.begin(), tail.begin() + window), replan.hold);
  const double tail_coverage = problem.Evaluate(tail_start, none).coverage;
  int search_iterations = 0;
  if (replan.search_start && searching) {
    ControlPlan search =
        replan.search_start(scenario, observation.vehicle_states, predicted.predictive,
                            predicted.world_steps, predicted.intervals);
    const double search_coverage = problem.Evaluate(search, none).coverage;
    if (search_coverage > tail_coverage) {
      run_from(std::move(search), search_coverage);
      const PlanMerit tail_merit{problem.MaxViolation(tail_start), tail_coverage};
      replanned.from_search_start =
          RanksAbove({replanned.max_violation, replanned.coverage}, tail_merit);
      search_iterations = replanned.optimised.iterations;
    }
  }
  if (!replanned.from_search_start) {
    run_from(std::move(tail_start), tail_coverage);
    replanned.optimised.iterations += search_iterations;  // both runs' cost
  }

  if (replan.first_look && searching) {
    // One step towards the plan whose looks see most first: the plan optimised again on the
    // predictive less what its predecessor's looks see, each rated on the predictive less what
    // its own earlier looks see.
    const auto discounted = [&](const ControlPlan& plan) {
      return ProblemOn(scenario, observation,
                       Predict(scenario, observation, grid, plan_steps, first, replan.hold, window,
                               PlannedLooks(scenario, problem, plan)),
                       plan_steps, replan.hold, alpha);
    };
    const ControlProblem after_flown = discounted(flown);
    replanned.seen_first_start = after_flown.Evaluate(flown, none).coverage;
    replanned.seen_first = replanned.seen_first_start;
    OptimisedPlan second = replan.optimiser(after_flown, flown);
    const int iterations = replanned.optimised.iterations + second.iterations;
    const double second_seen = discounted(second.controls).Evaluate(second.controls, none).coverage;
    const double second_violation = problem.MaxViolation(second.controls);
    if (second_seen > replanned.seen_first &&
        second_violation <= std::max(replanned.max_violation, kSeparatedViolation)) {
      flown = second.controls;
      replanned.optimised = std::move(second);  // its account (optimality) is the flown plan's
      replanned.max_violation = second_violation;
      replanned.coverage = problem.Evaluate(flown, none).coverage;
      replanned.seen_first = second_seen;
      replanned.from_first_look = true;
    }
    replanned.optimised.iterations = iterations;  // both runs' cost
  }
  replanned.controls = Repeated(flown, replan.hold, window);
  replanned.controls.insert(replanned.controls.end(), tail.begin() + window, tail.end());
  replanned.window = window;
  return replanned;
}

}  // namespace trackcover::planners
