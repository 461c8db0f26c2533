#pragma once
// The closed-loop planner interface the world calls in the first phase of every step.
// Concrete planners and their registry live in planners/; sim only knows this contract.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "trackcover/sim/events.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_belief.hpp"

namespace trackcover::sim {

// What a planner may see at the start of a step: never the target's true track.
struct Observation {
  int step = 0;       // 0-based index of the step about to be taken
  double time = 0.0;  // t_step
  std::span<const Eigen::VectorXd> vehicle_states;
  std::span<const DetectionEvent> detections_so_far;
  // Every sensor's report at the end of the previous step (empty at step 0), and the posterior
  // over each target learnt from every report so far (empty when the world keeps no belief).
  std::span<const Look> last_looks;
  std::span<const TargetBelief> beliefs;
  bool new_detection = false;  // some sensor reported a detection at the end of the last step
};

// An optimising planner's first-order optimality at the plan its method ends with (planners'
// first_order_optimality.hpp says how it is measured): `converged` is exactly both within
// their tolerances, on the method's own plan.
struct OptimalityReport {
  double stationarity = 0.0;  // K || P_box(u + grad L) - u ||_inf, per control
  double stationarity_tolerance = 0.0;
  double stationarity_absolute = 0.0;    // || P_box(u + grad L) - u ||_inf
  double separation_violation_m2 = 0.0;  // max (r_i + r_l)^2 - ||s_i - s_l||^2 over its times
  double separation_tolerance_m2 = 0.0;
  std::string multipliers;  // which multipliers the Lagrangian's gradient was taken at
  std::vector<double> stationarity_history;  // per accepted iteration, where the method sees it
};

// What a planner says about its own planning, for plan.json and benchmark logs.
struct PlanReport {
  int iterations = 0;
  bool converged = false;  // an optimality test passed (optimising planners: `optimality`)
  double max_constraint_violation = 0.0;  // max (r_i + r_l)^2 - ||s_i - s_l||^2 in its plan, m^2
  // Per accepted iteration, where it iterates (vim: Phi = J - control cost - separation
  // penalty, which never falls within an augmented-Lagrangian round; greedy: J per site):
  std::vector<double> objective_history;
  std::vector<double> coverage_history;        // J on the planner's own time grid
  std::vector<double> violation_history;       // max (r_i + r_l)^2 - ||s_i - s_l||^2, m^2
  std::vector<double> control_change_history;  // max |u change| of the iteration
  double plan_seconds = 0.0;                   // its own time in Setup, shared precomputation apart
  // Optimising planners (vim, direct): the solver's own account of why it stopped (direct:
  // Ipopt's ApplicationReturnStatus or NLopt's result, by name); empty where there is none.
  std::string solver_status;
  // What it flies instead of its optimiser's own plan, and why (empty: that plan). "start" when
  // it is the initial guess, because the optimiser's own plan ended below it; then
  // optimised_objective, not the flown J, is the method's.
  std::string fallback;
  // J (at the world's steps, without contacts) of the optimiser's own plan, flown or not.
  std::optional<double> optimised_objective;
  // Optimising planners: the initial guess the flown plan was optimised from (an `init` or
  // `second_start` choice); empty for the others.
  std::string start;
  std::optional<OptimalityReport> optimality;  // optimising planners only
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string Name() const = 0;
  // Once, before the first step, from the scenario and the vehicles' initial states.
  virtual void Setup(const Scenario& scenario, std::span<const Eigen::VectorXd> initial_states) = 0;
  // One control per vehicle; components outside [-1, 1] are clamped by the world and counted.
  virtual void Act(const Observation& observation, std::span<Eigen::Vector2d> controls) = 0;
  // Where vehicle i intends to be over the horizon (rendering, reports); empty if reactive.
  virtual std::vector<Eigen::Vector2d> PlannedPath(int /*vehicle*/) const { return {}; }
  virtual PlanReport Report() const { return {}; }
  // Whether Act reads Observation.beliefs: the world then keeps a particle belief per target
  // (its cost is particles x targets x sensors per step), otherwise it keeps none.
  virtual bool UsesBelief() const { return false; }
  // A copy in the current state, which then acts exactly as this planner would: the Monte-Carlo
  // closed loop sets a planner up once per condition and flies a copy per track. nullptr when
  // the planner cannot be copied (the caller then sets up a new one).
  virtual std::unique_ptr<Planner> Clone() const { return nullptr; }
};

}  // namespace trackcover::sim
