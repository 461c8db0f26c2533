#include "direct_planner.hpp"

#include "direct_nlp.hpp"
#include "optimal_control_planner.hpp"

namespace trackcover::planners {

PlannerEntry DirectPlannerEntry() {
  PlannerEntry entry;
  entry.name = "direct";
  entry.summary =
      "direct method: states and controls transcribed at the same K points into an NLP with "
      "exact first derivatives, solved by Ipopt (the paper's comparison for VIM)";
  entry.params = OptimalControlParams();
  entry.params.push_back({"max_iterations",
                          ParamType::kInt,
                          "500",
                          1.0,
                          1e6,
                          {},
                          "Ipopt iterations per constraint-generation round"});
  entry.params.push_back({"tolerance",
                          ParamType::kDouble,
                          "1e-6",
                          1e-12,
                          1.0,
                          {},
                          "Ipopt's convergence tolerance (tol)"});
  entry.params.push_back(
      {"max_seconds",
       ParamType::kDouble,
       "1e6",
       1e-3,
       1e9,
       {},
       "time budget over all constraint-generation rounds (Ipopt's max_cpu_time: the rest of it)"});
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    OptimalControlPlanner::PlanSteps(context.scenario(), values);
    DirectSettings settings;
    settings.max_iterations = values.Int("max_iterations");
    settings.tolerance = values.Double("tolerance");
    settings.max_seconds = values.Double("max_seconds");
    return std::make_unique<OptimalControlPlanner>(
        "direct", context, values, [settings](const ControlProblem& problem, ControlPlan initial) {
          DirectResult r = SolveDirect(problem, initial, settings);
          return OptimisedPlan{std::move(r.controls),
                               r.iterations,
                               r.converged,
                               std::move(r.objective_history),
                               {},
                               {},
                               {}};
        });
  };
  return entry;
}

}  // namespace trackcover::planners
