#include "optimal_control/vim_planner.hpp"

#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/vim_optimizer.hpp"

namespace trackcover::planners {

PlannerEntry VimPlannerEntry(std::vector<PlannerEntry> init_planners,
                             std::optional<PlannerEntry> separated) {
  PlannerEntry entry;
  entry.name = "vim";
  entry.summary =
      "geometric-transversals optimal control (section IV): Euler-Lagrange conditions solved by "
      "a consistent variational iteration, separation by augmented Lagrangian";
  entry.params = OptimalControlParams(init_planners);
  const auto shared_init = std::make_shared<const BaselinePlanners>(
      BaselinePlanners{std::move(init_planners), std::move(separated)});
  entry.params.push_back({"update",
                          ParamType::kChoice,
                          "quasi_newton",
                          std::nullopt,
                          std::nullopt,
                          {"quasi_newton", "hamiltonian"},
                          "control correction towards u = sat(K B^T lambda / 2 alpha): projected "
                          "L-BFGS on the costate gradient, or the relaxed Hamiltonian maximiser"});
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
       64.0,
       {},
       "each evaluation of the objective split over this many threads (the same plan bit for "
       "bit; leave 1 where plans already run in parallel, as in montecarlo)"});
  entry.check = [](const sim::Scenario& scenario, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(scenario, values);
  };
  entry.needs = OptimalControlNeeds;
  entry.make = [shared_init](const PlanningContext& context, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(context.scenario(), values);
    VimSettings settings;
    settings.update = values.Choice("update") == "hamiltonian" ? VimUpdate::kHamiltonian
                                                               : VimUpdate::kQuasiNewton;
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
    if (context.WantsProgress()) {
      settings.progress = [&context](const VimProgress& p) {
        context.ReportProgress({"optimising", p.iterations, p.coverage, p.violation});
      };
    }
    return std::make_unique<OptimalControlPlanner>(
        "vim", context, values,
        [settings](const ControlProblem& problem, ControlPlan initial) {
          VimResult r = RunVim(problem, std::move(initial), settings);
          return OptimisedPlan{std::move(r.controls),
                               r.iterations,
                               r.converged,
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
