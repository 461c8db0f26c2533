#include "vim_planner.hpp"

#include "optimal_control_planner.hpp"
#include "vim_optimizer.hpp"

namespace trackcover::planners {

PlannerEntry VimPlannerEntry() {
  PlannerEntry entry;
  entry.name = "vim";
  entry.summary =
      "geometric-transversals optimal control (section IV): Euler-Lagrange conditions solved by "
      "a consistent variational iteration, separation by augmented Lagrangian";
  entry.params = OptimalControlParams();
  entry.params.push_back({"max_iterations",
                          ParamType::kInt,
                          "100",
                          1.0,
                          1e6,
                          {},
                          "iterations per augmented-Lagrangian round"});
  entry.params.push_back(
      {"max_rounds",
       ParamType::kInt,
       "4",
       1.0,
       1000.0,
       {},
       "augmented-Lagrangian multiplier updates for the separation constraints"});
  entry.params.push_back({"tolerance",
                          ParamType::kDouble,
                          "1e-6",
                          0.0,
                          1.0,
                          {},
                          "converged when Phi changes by less than this (relative) and u by less "
                          "than 100x this"});
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(context.scenario(), values);
    VimSettings settings;
    settings.max_iterations = values.Int("max_iterations");
    settings.max_rounds = values.Int("max_rounds");
    settings.tolerance_merit = values.Double("tolerance");
    settings.tolerance_control = 100.0 * values.Double("tolerance");
    return std::make_unique<OptimalControlPlanner>(
        "vim", context, values, [settings](const ControlProblem& problem, ControlPlan initial) {
          VimResult r = RunVim(problem, std::move(initial), settings);
          return OptimisedPlan{std::move(r.controls), r.iterations, r.converged,
                               std::move(r.merit_history)};
        });
  };
  return entry;
}

}  // namespace trackcover::planners
