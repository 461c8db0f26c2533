#include "optimal_control/vim_planner.hpp"

#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/vim_optimizer.hpp"

namespace trackcover::planners {

PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners) {
  PlannerEntry entry;
  entry.name = "vim";
  entry.summary =
      "geometric-transversals optimal control (section IV): Euler-Lagrange conditions solved by "
      "a consistent variational iteration, separation by augmented Lagrangian";
  entry.params = OptimalControlParams(init_planners);
  const auto shared_init =
      std::make_shared<const std::vector<PlannerEntry>>(std::move(init_planners));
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
  entry.params.push_back({"tolerance",
                          ParamType::kDouble,
                          "1e-6",
                          0.0,
                          1.0,
                          {},
                          "a round ends when Phi changes by less than this (relative) in three "
                          "iterations running, or no control moves by more than this"});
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
       2.0,
       {},
       "2: the restart runs on a second thread beside the first run instead of "
       "after it (the same plan; leave 1 where plans already run in parallel, as "
       "in montecarlo)"});
  entry.check = [](const sim::Scenario& scenario, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(scenario, values);
  };
  entry.needs = OptimalControlNeeds;
  entry.make = [shared_init](const PlanningContext& context, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(context.scenario(), values);
    VimSettings settings;
    const std::string method = values.Choice("method");
    settings.method = method == "paper"         ? VimMethod::kPaper
                      : method == "hamiltonian" ? VimMethod::kHamiltonian
                                                : VimMethod::kAdjointLbfgs;
    settings.paper.integrals = values.Choice("integrals") == "euler"
                                   ? NestedIntegrals::kEuler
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
    return std::make_unique<OptimalControlPlanner>(
        "vim", context, values,
        [settings](const ControlProblem& problem, ControlPlan initial) {
          VimResult r = RunVim(problem, std::move(initial), settings);
          return OptimisedPlan{std::move(r.controls),
                               r.iterations,
                               r.converged,
                               {},  // solver_status: VIM's rounds are its own (converged)
                               std::move(r.merit_history),
                               std::move(r.coverage_history),
                               std::move(r.violation_history),
                               std::move(r.control_change_history)};
        },
        shared_init);
  };
  return entry;
}

}  // namespace trackcover::planners
