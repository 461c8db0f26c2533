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
  std::vector<std::string> second_choices = init_choices;
  second_choices.push_back("none");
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
      {"second_start", ParamType::kChoice, init_choices.front(), std::nullopt, std::nullopt,
       second_choices,
       "a second optimisation from this start when init is another (none: off); the plan "
       "flown is the better of the two, separated first, then J (plan.json: start)"},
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
      second_start_(values.Choice("second_start")),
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

std::unique_ptr<sim::Planner> OptimalControlPlanner::MakeBaseline(const std::string& start) const {
  if (start == "zero") return nullptr;
  for (const PlannerEntry& entry : init_planners_->init) {
    if (entry.name == start) return entry.make(context_, ValidateParams(start, entry.params, {}));
  }
  throw std::logic_error("initial-guess planner '" + start + "' was not handed in");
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
                                        int first_plan_step, ControlPlan initial,
                                        PlanChoice* choice) {
  const ControlProblem problem(context_, scenario, states, plan_steps_, first_plan_step,
                               plan_steps_ - first_plan_step, alpha_, hold_);
  OptimisedPlan result = optimiser_(problem, initial);
  Account(result);
  const int from_step = first_plan_step * hold_;
  // Never fly a plan that ranks below its start (the guarantee): a separated plan beats
  // a start that breaks separation (a baseline's crossing transits) whatever their J, and one
  // that overlaps more than its start never replaces it.
  const PlanMerit start{problem.MaxViolation(initial),
                        WorldObjective(scenario, states, from_step, initial, hold_)};
  const PlanMerit final{problem.MaxViolation(result.controls),
                        WorldObjective(scenario, states, from_step, result.controls, hold_)};
  const bool keep_start = RanksAbove(start, final);
  if (keep_start) report_.converged = false;  // the start, not the method's end point
  if (first_plan_step == 0) {
    report_.fallback = keep_start ? "start" : "";
    report_.optimised_objective = final.j;
  }
  if (choice) *choice = {keep_start ? start : final, start, keep_start};
  report_.max_constraint_violation = keep_start ? start.violation : final.violation;
  return keep_start ? std::move(initial) : std::move(result.controls);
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

OptimalControlPlanner::Candidate OptimalControlPlanner::StartFrom(
    const sim::Scenario& scenario, std::span<const Eigen::VectorXd> initial_states,
    sim::Planner* baseline) {
  report_ = {};
  PlanChoice choice;
  Candidate c;
  c.plan =
      Plan(scenario, initial_states, 0, InitialGuess(scenario, initial_states, baseline), &choice);
  c.merit = choice.flown;
  // Block-averaging the baseline's controls onto the planner grid can cost a little J; the
  // baseline's own world-step controls are the start VIM must not rank below.
  const PlanMerit world_start{
      choice.start.violation,
      baseline_world_controls_.empty()
          ? 0.0
          : WorldObjective(scenario, initial_states, 0, baseline_world_controls_, 1)};
  if (!baseline_world_controls_.empty() && RanksAbove(world_start, choice.flown)) {
    c.tracker = PlanTracker(scenario, initial_states, baseline_world_controls_, feedback_weight_);
    c.plan = BlockMeans(baseline_world_controls_, hold_);  // what a re-plan starts from
    report_.fallback = "start";
    report_.converged = false;
    c.flown = baseline_world_controls_;
    c.flown_hold = 1;
    c.flown_is_plan = false;
    c.merit = world_start;
  } else {
    c.tracker = PlanTracker(scenario, initial_states, c.plan, feedback_weight_);
    c.flown = c.plan;
    c.flown_hold = hold_;
    c.flown_is_plan = !choice.kept_start;
  }
  c.report = report_;
  return c;
}

void OptimalControlPlanner::Setup(const sim::Scenario& scenario,
                                  std::span<const Eigen::VectorXd> initial_states) {
  // Shared precomputation first, so plan_seconds is the planner's own time only.
  context_.UniformTimeCoverage(plan_steps_);
  context_.WorldStepCoverage();
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    context_.CoverageField(plan_steps_, sensor.fov_radius);
  }
  const std::unique_ptr<sim::Planner> baseline = MakeBaseline(init_);
  const bool second = second_start_ != "none" && second_start_ != init_;
  const std::unique_ptr<sim::Planner> second_baseline =
      second ? MakeBaseline(second_start_) : nullptr;
  const auto own = std::chrono::steady_clock::now();
  scenario_ = scenario;
  fallback_.reset();
  Candidate chosen = StartFrom(scenario, initial_states, baseline.get());
  chosen.report.start = init_;
  if (second) {
    // Globalisation by a second start (issue 19, item 4): the default start, greedy's sites, is
    // where the optimiser does best; from another, it runs again from there and keeps the
    // better plan, so the flown plan does not depend on init being well chosen.
    Candidate other = StartFrom(scenario, initial_states, second_baseline.get());
    other.report.start = second_start_;
    const int iterations = chosen.report.iterations + other.report.iterations;
    if (RanksAbove(other.merit, chosen.merit)) chosen = std::move(other);
    chosen.report.iterations = iterations;  // both runs' cost
  }
  plan_ = std::move(chosen.plan);
  tracker_ = std::move(chosen.tracker);
  report_ = std::move(chosen.report);
  FallBackIfOverlapping(scenario, initial_states, chosen.flown, chosen.flown_hold,
                        chosen.flown_is_plan);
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
