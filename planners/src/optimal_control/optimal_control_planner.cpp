#include "optimal_control/optimal_control_planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "closed_loop/predictive.hpp"
#include "optimal_control/belief_replan.hpp"
#include "sites/separation_keeper.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/world.hpp"

namespace trackcover::planners {

std::vector<ParamDecl> OptimalControlParams(const std::vector<PlannerEntry>& init_planners,
                                            bool closed_loop) {
  std::vector<std::string> init_choices;
  for (const PlannerEntry& entry : init_planners) init_choices.push_back(entry.name);
  init_choices.push_back("zero");
  return {
      {"steps",
       ParamType::kInt,
       "0",
       0.0,
       1e6,
       {},
       "K, control intervals over the horizon; must divide the world's steps (0: the largest "
       "divisor of the world's steps not above 100)"},
      {"alpha",
       ParamType::kDouble,
       "0.0001",
       0.0,
       1e6,
       {},
       "control weight alpha of eq. 17 (Phi = J - (1/K) sum alpha |u|^2)"},
      {"init", ParamType::kChoice, init_choices.front(), std::nullopt, std::nullopt, init_choices,
       "initial guess: the controls a baseline flies from the same starts, or u = 0"},
      {"feedback_weight",
       ParamType::kDouble,
       "0.001",
       Exclusive(0.0),
       1e6,
       {},
       "LQR control weight of the feedback that tracks the plan when contacts push a vehicle"},
      ReplanPeriodParam(closed_loop),
  };
}

int OptimalControlPlanner::PlanSteps(const sim::Scenario& scenario, const ParamValues& values) {
  const int world_steps = scenario.NumSteps();
  int steps = values.Int("steps");
  if (steps == 0) {
    steps = std::min(world_steps, 100);
    while (world_steps % steps != 0) --steps;
  }
  if (world_steps % steps != 0) {
    throw sim::ScenarioError(ParamLocation(scenario, "steps"), "planner.params.steps",
                             "steps = " + std::to_string(steps) + " must divide the world's " +
                                 std::to_string(world_steps) +
                                 " steps (each control is held for whole world steps)");
  }
  return steps;
}

void OptimalControlPlanner::CheckParams(const sim::Scenario& scenario, const ParamValues& values) {
  PlanSteps(scenario, values);
  CheckLoopSettings(scenario, values, /*open_loop_replans=*/true);
}

PrecomputationNeeds OptimalControlNeeds(const sim::Scenario& scenario, const ParamValues& values) {
  // Setup's tables (the planner grid's marginals and P_d fields, the world's marginals); the
  // `init` baselines (greedy, potential) need only the world's marginals.
  const int steps = OptimalControlPlanner::PlanSteps(scenario, values);
  return {{steps, scenario.NumSteps()}, {steps}};
}

OptimalControlPlanner::OptimalControlPlanner(std::string name, const PlanningContext& context,
                                             const ParamValues& values, PlanOptimiser optimiser,
                                             InitialGuessPlanners init_planners,
                                             BeliefReplan belief_replan)
    : name_(std::move(name)),
      context_(context),
      optimiser_(std::move(optimiser)),
      init_planners_(std::move(init_planners)),
      alpha_(values.Double("alpha")),
      init_(values.Choice("init")),
      feedback_weight_(values.Double("feedback_weight")),
      loop_(ReadLoopSettings(values)),
      belief_replan_(std::move(belief_replan)) {
  const sim::Scenario& scenario = context.scenario();
  plan_steps_ = PlanSteps(scenario, values);
  hold_ = scenario.NumSteps() / plan_steps_;
  // Re-plan only on the planner grid, so the remaining horizon keeps its intervals (and, in
  // open loop, reuses the prior's time marginals).
  const int world = loop_.PeriodSteps(scenario);
  const int every = ((world + hold_ - 1) / hold_) * hold_;  // 0: never
  schedule_ = ReplanSchedule(every, loop_.SpacingSteps(scenario), hold_, loop_.closed);
}

std::unique_ptr<sim::Planner> OptimalControlPlanner::MakeBaseline() const {
  if (init_ == "zero") return nullptr;
  for (const PlannerEntry& entry : init_planners_->init) {
    if (entry.name == init_) return entry.make(context_, ValidateParams(init_, entry.params, {}));
  }
  throw std::logic_error("initial-guess planner '" + init_ + "' was not handed in");
}

ControlPlan OptimalControlPlanner::InitialGuess(const sim::Scenario& scenario,
                                                std::span<const Eigen::VectorXd> initial_states,
                                                sim::Planner* baseline) {
  const int n = scenario.NumSensors();
  ControlPlan plan(plan_steps_, std::vector<Eigen::Vector2d>(n, Eigen::Vector2d::Zero()));
  baseline_world_controls_.clear();
  if (!baseline) return plan;
  // Fly the baseline in the world from the same starts and hold its controls' block means.
  std::vector<Eigen::Vector2d> starts;
  for (const Eigen::VectorXd& s : initial_states) starts.push_back(s.head<2>());
  sim::World world(scenario, starts, {});
  baseline->Setup(scenario, world.state().vehicle_states);
  while (!world.Done()) {
    const int k = world.state().step;
    world.Step(*baseline);
    baseline_world_controls_.push_back(world.state().last_controls);
    for (int i = 0; i < n; ++i) plan[k / hold_][i] += world.state().last_controls[i] / hold_;
  }
  return plan;
}

namespace {

// Whether every pair once apart stays apart and every pair that starts too close parts, over
// positions[k][i] (row 0 the start).
bool KeepsApart(const sim::Scenario& scenario,
                const std::vector<std::vector<Eigen::Vector2d>>& positions) {
  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : scenario.sensors) radii.push_back(sensor.fov_radius);
  const SeparationOnceApart once_apart = SeparationViolationOnceApart(positions, radii);
  return once_apart.violation <= kSeparatedViolation && once_apart.pairs_never_apart == 0;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> OptimalControlPlanner::Rollout(
    const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states, const ControlPlan& plan,
    int hold) const {
  const int n = scenario.NumSensors();
  std::vector<std::vector<Eigen::Vector2d>> positions(scenario.NumSteps() + 1,
                                                      std::vector<Eigen::Vector2d>(n));
  for (int i = 0; i < n; ++i) {
    const sim::DiscreteDynamics d =
        sim::Discretize(scenario.sensors[i].dynamics, scenario.time_step);
    Eigen::VectorXd s = states[i];
    positions[0][i] = s.head<2>();
    for (int k = 0; k < scenario.NumSteps(); ++k) {
      s = d.ad * s + d.bd * plan[k / hold][i];
      positions[k + 1][i] = s.head<2>();
    }
  }
  return positions;
}

void OptimalControlPlanner::FallBackIfOverlapping(const sim::Scenario& scenario,
                                                  std::span<const Eigen::VectorXd> initial_states,
                                                  const ControlPlan& flown, int hold,
                                                  bool flown_is_plan) {
  if (!init_planners_->separated || scenario.NumSensors() < kKeepApartSensors) return;
  // The optimiser's plan keeps apart what it imposes; a baseline's controls are judged flown.
  const bool apart = flown_is_plan
                         ? report_.max_constraint_violation <= kSeparatedViolation
                         : KeepsApart(scenario, Rollout(scenario, initial_states, flown, hold));
  if (apart) return;
  const PlannerEntry& entry = *init_planners_->separated;
  std::unique_ptr<sim::Planner> fallback =
      entry.make(context_, ValidateParams(entry.name, entry.params, {}));
  fallback->Setup(scenario, initial_states);
  std::vector<std::vector<Eigen::Vector2d>> positions(scenario.NumSteps() + 1);
  for (int i = 0; i < scenario.NumSensors(); ++i) {
    const std::vector<Eigen::Vector2d> path = fallback->PlannedPath(i);
    if (path.size() != positions.size()) return;  // no contact-free rollout to judge it by
    for (std::size_t k = 0; k < path.size(); ++k) positions[k].push_back(path[k]);
  }
  if (!KeepsApart(scenario, positions)) return;
  report_.fallback = entry.name + " (its FoVs kept apart; neither the plan nor its start were)";
  report_.converged = false;  // not the method's own end point
  report_.max_constraint_violation = fallback->Report().max_constraint_violation;
  fallback_ = std::move(fallback);
}

double OptimalControlPlanner::WorldObjective(const sim::Scenario& scenario,
                                             std::span<const Eigen::VectorXd> states, int from_step,
                                             const ControlPlan& plan, int hold) const {
  const sim::FastCoverage& coverage = context_.WorldStepCoverage();
  const int world_steps = scenario.NumSteps();
  double total = 0.0;
  for (int i = 0; i < scenario.NumSensors(); ++i) {
    const sim::DiscreteDynamics d =
        sim::Discretize(scenario.sensors[i].dynamics, scenario.time_step);
    Eigen::VectorXd s = states[i];
    for (int k = from_step; k < world_steps; ++k) {
      s = d.ad * s + d.bd * plan[(k - from_step) / hold][i];
      total += coverage.Pd(k, s.head<2>(), scenario.sensors[i].fov_radius);
    }
  }
  return total / world_steps;
}

ControlPlan OptimalControlPlanner::Plan(const sim::Scenario& scenario,
                                        std::span<const Eigen::VectorXd> states,
                                        int first_plan_step, ControlPlan initial, double* planned_j,
                                        bool* separated_start, bool* kept_start) {
  const ControlProblem problem(context_, scenario, states, plan_steps_, first_plan_step,
                               plan_steps_ - first_plan_step, alpha_, hold_);
  OptimisedPlan result = optimiser_(problem, initial);
  Account(result);
  const int from_step = first_plan_step * hold_;
  const double start_j = WorldObjective(scenario, states, from_step, initial, hold_);
  const double final_j = WorldObjective(scenario, states, from_step, result.controls, hold_);
  // Never fly a plan with a lower J than a start that is as separated (the guarantee).
  // A separated plan beats a start that breaks separation (a baseline's crossing transits),
  // whatever their J: overlapping FoVs count shared probability twice.
  const double final_violation = problem.MaxViolation(result.controls);
  const bool separates =
      final_violation <= kSeparatedViolation && problem.MaxViolation(initial) > kSeparatedViolation;
  const bool keep_start = final_j < start_j && !separates;
  if (kept_start) *kept_start = keep_start;
  if (keep_start) report_.converged = false;  // the start, not the method's end point
  if (first_plan_step == 0) {
    report_.fallback = keep_start ? "start" : "";
    report_.optimised_objective = final_j;
  }
  // (*separated_start: the plan won by separating the start, so the baseline's own controls,
  // which overlap as the start does, are no better.)
  if (planned_j) *planned_j = keep_start ? start_j : final_j;
  if (separated_start) *separated_start = separates && !keep_start;
  ControlPlan flown = keep_start ? std::move(initial) : std::move(result.controls);
  report_.max_constraint_violation = keep_start ? problem.MaxViolation(flown) : final_violation;
  return flown;
}

void OptimalControlPlanner::Account(const OptimisedPlan& result) {
  report_.iterations += result.iterations;
  // Exactly the first-order test at the method's own plan (a fallback clears it afterwards).
  report_.converged = result.optimality.Met(result.tolerances);
  sim::OptimalityReport optimality;
  optimality.stationarity = result.optimality.stationarity;
  optimality.stationarity_tolerance = result.tolerances.stationarity;
  optimality.stationarity_absolute = result.optimality.stationarity_absolute;
  optimality.separation_violation_m2 = result.optimality.separation_violation;
  optimality.separation_tolerance_m2 = result.tolerances.violation;
  optimality.multipliers = result.multipliers;
  optimality.stationarity_history = result.stationarity_history;
  if (result.optimality.measured) report_.optimality = std::move(optimality);
  report_.solver_status = result.solver_status;
  const auto append = [](std::vector<double>& to, const std::vector<double>& from) {
    to.insert(to.end(), from.begin(), from.end());
  };
  append(report_.objective_history, result.objective_history);
  append(report_.coverage_history, result.coverage_history);
  append(report_.violation_history, result.violation_history);
  append(report_.control_change_history, result.control_change_history);
}

void OptimalControlPlanner::Setup(const sim::Scenario& scenario,
                                  std::span<const Eigen::VectorXd> initial_states) {
  // Shared precomputation first, so plan_seconds is the planner's own time only.
  context_.UniformTimeCoverage(plan_steps_);
  context_.WorldStepCoverage();
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    context_.CoverageField(plan_steps_, sensor.fov_radius);
  }
  const std::unique_ptr<sim::Planner> baseline = MakeBaseline();
  const auto own = std::chrono::steady_clock::now();
  scenario_ = scenario;
  report_ = {};
  fallback_.reset();
  double planned_j = 0.0;
  bool separated_start = false;
  bool kept_start = false;
  plan_ = Plan(scenario, initial_states, 0, InitialGuess(scenario, initial_states, baseline.get()),
               &planned_j, &separated_start, &kept_start);
  tracker_ = PlanTracker(scenario, initial_states, plan_, feedback_weight_);
  // Block-averaging the baseline's controls onto the planner grid can cost a little J; the
  // baseline's own world-step controls are the start VIM must not end below (unless the plan
  // won by separating what the start did not).
  if (!baseline_world_controls_.empty() && !separated_start &&
      WorldObjective(scenario, initial_states, 0, baseline_world_controls_, 1) > planned_j) {
    tracker_ = PlanTracker(scenario, initial_states, baseline_world_controls_, feedback_weight_);
    plan_ = BlockMeans(baseline_world_controls_, hold_);  // what a re-plan starts from
    report_.fallback = "start";
    report_.converged = false;
    FallBackIfOverlapping(scenario, initial_states, baseline_world_controls_, 1, false);
  } else {
    FallBackIfOverlapping(scenario, initial_states, plan_, hold_, !kept_start);
  }
  if (loop_.closed) {
    predictive_grid_ = PredictiveGrid(scenario, context_.Coverage().Grid(), belief_replan_.cell);
  }
  report_.plan_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - own).count();
}

void OptimalControlPlanner::Act(const sim::Observation& observation,
                                std::span<Eigen::Vector2d> controls) {
  if (fallback_) {
    fallback_->Act(observation, controls);
    return;
  }
  const int k = observation.step;
  if (schedule_.Due(observation)) {
    if (loop_.closed) {
      ReplanOnBelief(observation);
    } else {
      ReplanOnPrior(observation);
    }
  }
  for (std::size_t i = 0; i < controls.size(); ++i) {
    controls[i] = tracker_.Control(k, static_cast<int>(i), observation.vehicle_states[i]);
  }
}

void OptimalControlPlanner::ReplanOnPrior(const sim::Observation& observation) {
  const int first = observation.step / hold_;
  ControlPlan tail(plan_.begin() + first, plan_.end());
  Fly(observation, Plan(scenario_, observation.vehicle_states, first, std::move(tail)));
}

void OptimalControlPlanner::ReplanOnBelief(const sim::Observation& observation) {
  const int first = observation.step / hold_;
  ReplannedTail replanned =
      ReplanTail(scenario_, observation, predictive_grid_, plan_steps_, first, belief_replan_,
                 alpha_, ControlPlan(plan_.begin() + first, plan_.end()));
  Account(replanned.optimised);
  report_.max_constraint_violation = replanned.max_violation;
  Fly(observation, std::move(replanned.controls));
}

void OptimalControlPlanner::Fly(const sim::Observation& observation, ControlPlan tail) {
  const int k = observation.step;
  std::copy(tail.begin(), tail.end(), plan_.begin() + k / hold_);
  tracker_.Replace(k, observation.vehicle_states, tail, hold_);
}

std::vector<Eigen::Vector2d> OptimalControlPlanner::PlannedPath(int vehicle) const {
  return fallback_ ? fallback_->PlannedPath(vehicle) : tracker_.PlannedPath(vehicle);
}

}  // namespace trackcover::planners
