#pragma once
// What the optimal-control planners (vim, direct) share: the planner time grid, the initial
// guess from a baseline's flown controls, the acceptance check against the start, and flying the
// plan in the closed loop through PlanTracker, with optional re-planning: from the prior (the
// open loop's receding horizon) or, with loop=closed (vim), from the belief's predictive.
#include <memory>
#include <optional>
#include <string>

#include "closed_loop/loop_params.hpp"
#include "closed_loop/replan_schedule.hpp"
#include "optimal_control/belief_replan.hpp"
#include "optimal_control/control_problem.hpp"
#include "optimal_control/plan_optimiser.hpp"
#include "optimal_control/plan_ranking.hpp"
#include "optimal_control/plan_tracker.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/planner_entry.hpp"
#include "trackcover/sim/planner.hpp"

namespace trackcover::planners {

// The planners whose flown controls may start the optimisation (the `init` choices besides
// zero), and one that keeps the FoVs apart, flown as the fallback when neither the plan nor the
// start does; handed in by whoever registers the planner: planners never look up the registry.
struct BaselinePlanners {
  std::vector<PlannerEntry> init;
  std::optional<PlannerEntry> separated;
};
using InitialGuessPlanners = std::shared_ptr<const BaselinePlanners>;

class OptimalControlPlanner : public sim::Planner {
 public:
  // Reads the shared parameters declared by OptimalControlParams(), and the loop's
  // (loop_params.hpp) where declared; belief_replan serves loop=closed.
  OptimalControlPlanner(std::string name, const PlanningContext& context, const ParamValues& values,
                        PlanOptimiser optimiser, InitialGuessPlanners init_planners,
                        BeliefReplan belief_replan = {});
  // The planner-grid K for these parameters; throws ScenarioError for an unusable choice.
  // Factories call it before constructing, so a bad parameter fails early.
  static int PlanSteps(const sim::Scenario& scenario, const ParamValues& values);
  // Every refusal of the shared parameters (PlanSteps and the loop's, loop_params.hpp), for the
  // entries' check and factory.
  static void CheckParams(const sim::Scenario& scenario, const ParamValues& values);
  std::string Name() const override { return name_; }
  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override;
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override;
  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const override;
  sim::PlanReport Report() const override { return report_; }
  bool UsesBelief() const override { return loop_.closed; }
  std::unique_ptr<sim::Planner> Clone() const override {
    return std::make_unique<OptimalControlPlanner>(*this);
  }

 private:
  // The baseline named `start` (an `init` choice; nullptr for zero), made before Setup's clock
  // starts: making it builds its shared per-scenario tables (greedy's candidate columns), which
  // are precomputation.
  std::unique_ptr<sim::Planner> MakeBaseline(const std::string& start) const;
  // What Setup would fly from one start: the plan (planner grid: what a re-plan starts from),
  // how it is flown, its report, and its rank.
  struct Candidate {
    ControlPlan plan;
    PlanTracker tracker;
    sim::PlanReport report;
    ControlPlan flown;  // the flown controls, each held flown_hold world steps
    int flown_hold = 1;
    bool flown_is_plan = true;  // the optimiser's plan (not its start) is flown
    PlanMerit merit;
  };
  // Optimises from `baseline`'s flown controls (u = 0 for nullptr) and ranks the plan against
  // the start, on the planner grid and, for the start, at its world steps.
  Candidate StartFrom(const sim::Scenario& scenario,
                      std::span<const Eigen::VectorXd> initial_states, sim::Planner* baseline);
  // Flies `baseline` from the starts; keeps its world-step controls in baseline_world_controls_.
  ControlPlan InitialGuess(const sim::Scenario& scenario,
                           std::span<const Eigen::VectorXd> initial_states, sim::Planner* baseline);
  // Positions [k][i] of the contact-free rollout of `plan` from `states` (row 0), each control
  // held `hold` world steps.
  std::vector<std::vector<Eigen::Vector2d>> Rollout(const sim::Scenario& scenario,
                                                    std::span<const Eigen::VectorXd> states,
                                                    const ControlPlan& plan, int hold) const;
  // When the plan that Setup chose does not keep the FoVs apart, flies the separated fallback
  // planner instead (Act and PlannedPath are then its own), if its plan does; from
  // kKeepApartSensors sensors on (separation_keeper.hpp), below which it flies as before.
  void FallBackIfOverlapping(const sim::Scenario& scenario,
                             std::span<const Eigen::VectorXd> initial_states,
                             const ControlPlan& flown, int hold, bool flown_is_plan);
  // J of a plan flown without contacts, at the world's steps from `from_step` to K.
  double WorldObjective(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states,
                        int from_step, const ControlPlan& plan, int hold) const;
  // The better of `initial` and the optimiser's plan (RanksAbove: separation, then J by
  // WorldObjective); what was chosen, and the start's rank, in *choice.
  struct PlanChoice {
    PlanMerit flown;
    PlanMerit start;
    bool kept_start = false;
  };
  ControlPlan Plan(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states,
                   int first_plan_step, ControlPlan initial, PlanChoice* choice = nullptr);
  // The optimiser's account of one run, added to the report.
  void Account(const OptimisedPlan& result);
  // Re-plans the remaining horizon from the observed states: from the prior (open loop) or
  // from the belief's predictive (closed loop), warm-started from the current plan's tail.
  void ReplanOnPrior(const sim::Observation& observation);
  void ReplanOnBelief(const sim::Observation& observation);
  // Flies `tail` (planner grid) from the observation's step on.
  void Fly(const sim::Observation& observation, ControlPlan tail);

  std::string name_;
  const PlanningContext& context_;
  PlanOptimiser optimiser_;
  InitialGuessPlanners init_planners_;
  int plan_steps_ = 0;
  int hold_ = 1;
  double alpha_ = 0.0;
  std::string init_;
  std::string second_start_;  // "none", or a second start besides init_
  double feedback_weight_ = 1e-3;
  LoopSettings loop_;
  BeliefReplan belief_replan_;
  ReplanSchedule schedule_;
  sim::GridGeometry predictive_grid_;  // closed loop
  sim::Scenario scenario_;
  ControlPlan plan_;                     // the whole horizon, planner grid
  ControlPlan baseline_world_controls_;  // the initial guess's baseline, world steps
  PlanTracker tracker_;
  // A planner owned by value: copies (Clone) get a clone of it.
  class OwnedPlanner {
   public:
    OwnedPlanner() = default;
    OwnedPlanner(const OwnedPlanner& other) : planner_(other ? other->Clone() : nullptr) {}
    OwnedPlanner& operator=(std::unique_ptr<sim::Planner> planner) {
      planner_ = std::move(planner);
      return *this;
    }
    explicit operator bool() const { return planner_ != nullptr; }
    sim::Planner* operator->() const { return planner_.get(); }
    void reset() { planner_.reset(); }

   private:
    std::unique_ptr<sim::Planner> planner_;
  };
  OwnedPlanner fallback_;  // flown instead of plan_ when set
  sim::PlanReport report_;
};

// steps, alpha, init (the names of `init_planners`, in order, then zero), feedback_weight,
// replan_period (its open-loop meaning).
// closed_loop: the planner also declares `loop` (replan_period's doc says what 0 means then).
std::vector<ParamDecl> OptimalControlParams(const std::vector<PlannerEntry>& init_planners,
                                            bool closed_loop = false);

// What vim and direct precompute: marginals at the planner grid and the world's steps, and the
// planner grid's P_d fields.
PrecomputationNeeds OptimalControlNeeds(const sim::Scenario& scenario, const ParamValues& values);

}  // namespace trackcover::planners
