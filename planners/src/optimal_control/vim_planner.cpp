#include "optimal_control/vim_planner.hpp"

#include <algorithm>

#include "closed_loop/loop_params.hpp"
#include "closed_loop/predictive.hpp"
#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/search_start.hpp"
#include "optimal_control/vim_optimizer.hpp"
#include "sites/separation_keeper.hpp"

namespace trackcover::planners {
namespace {

// Closed-loop defaults, measured on paper_fig5 (docs/closed-loop.md, "Defaults"): a re-plan
// keeps the planner grid (a control per planner interval), and runs a first round of 10
// iterations (it starts from the current plan, near its optimum) and at most five more of 15,
// which part the FoVs, over the next 15 s (a receding horizon: half the CPU of planning to Tf
// for about as much time in view).
constexpr int kReplanHold = 1;
constexpr int kReplanIterations = 10;
constexpr int kReplanRounds = 6;
constexpr int kReplanRoundIterations = 15;
constexpr double kReplanHorizonSeconds = 15.0;

PlanOptimiser VimOptimiser(const VimSettings& settings) {
  return [settings](const ControlProblem& problem, ControlPlan initial) {
    VimResult r = RunVim(problem, std::move(initial), settings);
    // The paper's round does not hand out its iterates' gradients (NaN entries): none reported.
    if (settings.method == VimMethod::kPaper) r.stationarity_history.clear();
    return OptimisedPlan{std::move(r.controls),
                         r.iterations,
                         r.converged,
                         {},  // solver_status: VIM's rounds are its own (converged)
                         std::move(r.merit_history),
                         std::move(r.coverage_history),
                         std::move(r.violation_history),
                         std::move(r.control_change_history),
                         r.optimality,
                         settings.optimality,
                         "augmented Lagrangian's, final",
                         std::move(r.stationarity_history)};
  };
}

VimSettings ReadVimSettings(const ParamValues& values) {
  VimSettings settings;
  const std::string method = values.Choice("method");
  settings.method = method == "paper"         ? VimMethod::kPaper
                    : method == "hamiltonian" ? VimMethod::kHamiltonian
                                              : VimMethod::kAdjointLbfgs;
  settings.paper.integrals = values.Choice("integrals") == "euler" ? NestedIntegrals::kEuler
                                                                   : NestedIntegrals::kRunningSums;
  settings.paper.relaxation =
      values.Choice("relaxation") == "none" ? PaperRelaxation::kNone : PaperRelaxation::kOpenLoop;
  settings.paper.tolerance = values.Double("fixed_point_tolerance");
  settings.max_iterations = values.Int("max_iterations");
  settings.round_iterations = values.Int("round_iterations");
  settings.initial_rho = values.Double("initial_rho");
  settings.restart_rho = values.Double("restart_rho");
  settings.max_rounds = values.Int("max_rounds");
  settings.tolerance_merit = values.Double("tolerance");
  settings.tolerance_control = values.Double("tolerance");
  settings.coarse_steps = values.Int("coarse_steps");
  settings.refine_budget = values.Double("refine_budget");
  settings.threads = values.Int("threads");
  settings.optimality.stationarity = values.Double("stationarity_tolerance");
  return settings;
}

}  // namespace

BeliefReplan VimBeliefReplan(const ParamValues& values) {
  // A re-plan starts from the current plan, already separated: the same coverage-first run cut
  // to a budget, replan_iterations in its first round, kReplanRounds in all, and no restart
  // (which doubled the cost for no more time in view on paper_fig5; docs/closed-loop.md,
  // "Defaults").
  VimSettings settings = ReadVimSettings(values);
  settings.max_iterations = values.Int("replan_iterations");
  settings.round_iterations = std::min(settings.round_iterations, kReplanRoundIterations);
  settings.max_rounds = std::min(settings.max_rounds, kReplanRounds);
  settings.restart_rho = 0.0;
  BeliefReplan replan;
  replan.cell = values.Double("predictive_cell");
  replan.hold = values.Int("replan_hold");
  replan.horizon = values.Double("replan_horizon");
  replan.first_look = values.Bool("first_look");
  replan.optimiser = VimOptimiser(settings);
  return replan;
}

PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners,
                             std::optional<PlannerEntry> separated) {
  PlannerEntry entry;
  entry.name = "vim";
  entry.summary =
      "geometric-transversals optimal control (section IV): Euler-Lagrange conditions solved by "
      "a consistent variational iteration, separation by augmented Lagrangian";
  entry.params = OptimalControlParams(init_planners, /*closed_loop=*/true);
  const auto shared_init = std::make_shared<const BaselinePlanners>(
      BaselinePlanners{std::move(init_planners), std::move(separated)});
  entry.params.push_back({"method",
                          ParamType::kChoice,
                          "adjoint_lbfgs",
                          std::nullopt,
                          std::nullopt,
                          {"adjoint_lbfgs", "hamiltonian", "paper"},
                          "correction towards u = sat(K B^T lambda / 2 alpha): projected L-BFGS on "
                          "the costate (adjoint) gradient, the Hamiltonian maximiser with a line "
                          "search, or the paper's iteration (eq. 26) with a relaxation"});
  entry.params.push_back(
      {"integrals",
       ParamType::kChoice,
       "running_sums",
       std::nullopt,
       std::nullopt,
       {"running_sums", "euler"},
       "method=paper: its nested integrals as running sums (O(n K) per "
       "iteration) or a fresh Euler sum per time (O(n K^2), the paper's count)"});
  entry.params.push_back({"relaxation",
                          ParamType::kChoice,
                          "open_loop",
                          std::nullopt,
                          std::nullopt,
                          {"open_loop", "none"},
                          "method=paper: u <- u + beta_l (u* - u) with beta_l = 2 / (l + 2) "
                          "(Frank-Wolfe's step), or beta = 1 (the iteration as written, which "
                          "does not converge)"});
  entry.params.push_back({"fixed_point_tolerance",
                          ParamType::kDouble,
                          "1e-3",
                          0.0,
                          1.0,
                          {},
                          "method=paper: a round converges when max |u - sat(K B^T lambda / 2 "
                          "alpha)| is at most this"});
  entry.params.push_back({"max_iterations",
                          ParamType::kInt,
                          "300",
                          1.0,
                          1e6,
                          {},
                          "iterations of the first augmented-Lagrangian round (coverage first)"});
  entry.params.push_back({"round_iterations",
                          ParamType::kInt,
                          "50",
                          1.0,
                          1e6,
                          {},
                          "iterations of each later round (parting the sensors)"});
  entry.params.push_back(
      {"max_rounds",
       ParamType::kInt,
       "10",
       1.0,
       1000.0,
       {},
       "augmented-Lagrangian multiplier updates for the separation constraints"});
  entry.params.push_back({"initial_rho",
                          ParamType::kDouble,
                          "1e-5",
                          Exclusive(0.0),
                          1e6,
                          {},
                          "separation weight of the first round (small: coverage first)"});
  entry.params.push_back({"restart_rho",
                          ParamType::kDouble,
                          "1e-3",
                          0.0,
                          1e6,
                          {},
                          "weight of the restart with the sensors apart when the first run ends "
                          "below its start or unseparated (0: never restart)"});
  entry.params.push_back({"first_run",
                          ParamType::kChoice,
                          "auto",
                          std::nullopt,
                          std::nullopt,
                          {"auto", "coverage", "apart"},
                          "coverage first at initial_rho, with the restart when it fails, or "
                          "only the restart's run, sensors apart at restart_rho from the first "
                          "iteration; auto: apart from 100 sensors on, where coverage first "
                          "stacks them"});
  entry.params.push_back({"tolerance",
                          ParamType::kDouble,
                          "1e-6",
                          0.0,
                          1.0,
                          {},
                          "a round ends when Phi changes by less than this (relative) in three "
                          "iterations running, or no control moves by more than this"});
  entry.params.push_back({"stationarity_tolerance",
                          ParamType::kDouble,
                          "1e-4",
                          0.0,
                          1.0,
                          {},
                          "converged means K || P_box(u + grad L) - u ||_inf (L: the augmented "
                          "Lagrangian at the final multipliers) at most this, and separation "
                          "within 1e-3 m^2; a round also stops there"});
  entry.params.push_back({"coarse_steps",
                          ParamType::kInt,
                          "100",
                          0.0,
                          1e6,
                          {},
                          "coarse to fine: when K is a multiple of this above it, solve first "
                          "with each control held K / coarse_steps intervals, then refine at K "
                          "(0: a single level)"});
  entry.params.push_back({"refine_budget",
                          ParamType::kDouble,
                          "1e6",
                          1.0,
                          1e12,
                          {},
                          "coarse to fine: the refinement's first round gets refine_budget / (n K) "
                          "iterations (the time of one round whatever the size)"});
  entry.params.push_back(
      {"threads",
       ParamType::kInt,
       "1",
       1.0,
       64.0,
       {},
       "each evaluation of the objective split over this many threads (the same plan bit for "
       "bit; leave 1 where plans already run in parallel, as in montecarlo)"});
  entry.params.push_back(LoopParam());
  entry.params.push_back(ReplanSpacingParam());
  entry.params.push_back(
      {"predictive_cell",
       ParamType::kDouble,
       "0",
       0.0,
       1e6,
       {},
       "m, closed loop: cell of the grid a re-plan builds the belief's predictive and its "
       "coverage fields on (0: the smallest FoV radius / " +
           ShortestText(kPredictiveCellsPerRadius) +
           ", and never below the belief grid's cell; docs/closed-loop.md measures the cost)"});
  entry.params.push_back({"replan_hold",
                          ParamType::kInt,
                          std::to_string(kReplanHold),
                          1.0,
                          1e6,
                          {},
                          "closed loop: a re-plan holds each control this many planner intervals "
                          "(more: fewer predictive times and a smaller problem, started from the "
                          "current plan's means over the held intervals)"});
  entry.params.push_back({"replan_horizon",
                          ParamType::kDouble,
                          ShortestText(kReplanHorizonSeconds),
                          0.0,
                          1e6,
                          {},
                          "s, closed loop: a re-plan optimises the controls of this much time "
                          "ahead and keeps the current plan's after it (a receding horizon; 0: "
                          "to Tf)"});
  entry.params.push_back({"replan_iterations",
                          ParamType::kInt,
                          std::to_string(kReplanIterations),
                          1.0,
                          1e6,
                          {},
                          "closed loop: iterations of a re-plan's first augmented-Lagrangian "
                          "round (warm-started: it starts near its optimum)"});
  entry.params.push_back({"search_start",
                          ParamType::kChoice,
                          "greedy",
                          std::nullopt,
                          std::nullopt,
                          {"greedy", "none"},
                          "closed loop, until a sensor first reports: a re-plan also starts from "
                          "the vehicles driven to greedy's sites on the same predictive, when the "
                          "predictive rates that above the current plan (a global start where "
                          "the plan's is local; none: the current plan only)"});
  entry.params.push_back({"first_look",
                          ParamType::kBool,
                          "true",
                          std::nullopt,
                          std::nullopt,
                          {},
                          "closed loop, until a sensor first reports: a re-plan optimises again "
                          "on the predictive less what its plan's own earlier looks would see, "
                          "and flies that when its looks see more first (the probability of a "
                          "first detection in the window, not the expected detections)"});
  // The re-plans' own settings: set for an open loop, which never reads them, they are refused.
  std::vector<ParamDecl> closed_only;
  for (const ParamDecl& decl : entry.params) {
    if (decl.name == "predictive_cell" || decl.name == "replan_hold" ||
        decl.name == "replan_horizon" || decl.name == "replan_iterations" ||
        decl.name == "search_start" || decl.name == "first_look") {
      closed_only.push_back(decl);
    }
  }
  entry.check = [closed_only](const sim::Scenario& scenario, const ParamValues& values) {
    OptimalControlPlanner::CheckParams(scenario, values);
    RefuseClosedLoopOnly(scenario, values, closed_only);
    if (values.Choice("first_run") == "apart" && values.Double("restart_rho") == 0.0) {
      throw sim::ScenarioError(ParamLocation(scenario, "first_run"), "planner.params.first_run",
                               "first_run = apart runs at restart_rho, which is 0");
    }
  };
  entry.needs = OptimalControlNeeds;
  entry.make = [shared_init, closed_only](const PlanningContext& context,
                                          const ParamValues& values) {
    OptimalControlPlanner::CheckParams(context.scenario(), values);
    RefuseClosedLoopOnly(context.scenario(), values, closed_only);
    VimSettings settings = ReadVimSettings(values);
    const bool large = context.scenario().NumSensors() >= kKeepApartSensors;
    settings.end_stacked_rounds = large;
    const std::string first_run = values.Choice("first_run");
    settings.coverage_first = first_run == "coverage" || (first_run == "auto" && !large);
    if (context.WantsProgress()) {
      settings.progress = [&context](const VimProgress& p) {
        context.ReportProgress({"optimising", p.iterations, p.coverage, p.violation});
      };
    }
    BeliefReplan replan = VimBeliefReplan(values);
    if (ReadLoopSettings(values).closed && values.Choice("search_start") == "greedy") {
      replan.search_start = GreedySearchStart(context);
    }
    return std::make_unique<OptimalControlPlanner>("vim", context, values, VimOptimiser(settings),
                                                   shared_init, std::move(replan));
  };
  return entry;
}

}  // namespace trackcover::planners
