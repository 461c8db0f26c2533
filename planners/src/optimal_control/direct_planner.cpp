#include "optimal_control/direct_planner.hpp"

#include "optimal_control/direct_nlp.hpp"
#include "optimal_control/first_order_optimality.hpp"
#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/slsqp_direct.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::planners {
namespace {

void CheckDirectSize(const sim::Scenario& scenario, int steps, bool slsqp) {
  double variables = 0.0;
  for (const sim::SensorSpec& s : scenario.sensors) {
    variables += static_cast<double>(steps) * (s.dynamics.StateDim() + 2);
  }
  if (variables > sim::limits::kMaxDirectVariables) {
    throw sim::ScenarioError(ParamLocation(scenario, "steps"), "planner.params.steps",
                             "the direct NLP would have " + sim::DescribeCount(variables) +
                                 " variables (" + std::to_string(steps) + " steps x " +
                                 std::to_string(scenario.NumSensors()) +
                                 " vehicles x (states + 2 controls)), more than the limit of " +
                                 sim::DescribeCount(sim::limits::kMaxDirectVariables) +
                                 ": lower planner.params.steps, use fewer vehicles, or use vim");
  }
  const double controls = 2.0 * steps * scenario.NumSensors();
  if (slsqp && controls > sim::limits::kMaxSqpVariables) {
    throw sim::ScenarioError(ParamLocation(scenario, "solver"), "planner.params.solver",
                             "SLSQP's dense NLP would have " + sim::DescribeCount(controls) +
                                 " variables (" + std::to_string(steps) + " steps x " +
                                 std::to_string(scenario.NumSensors()) +
                                 " vehicles x 2 controls), more than its limit of " +
                                 sim::DescribeCount(sim::limits::kMaxSqpVariables) +
                                 ": lower planner.params.steps, use fewer vehicles, or use "
                                 "solver=ipopt");
  }
}

}  // namespace

PlannerEntry DirectPlannerEntry(std::vector<PlannerEntry> init_planners,
                                std::optional<PlannerEntry> separated) {
  PlannerEntry entry;
  entry.name = "direct";
  entry.summary =
      "direct method (the paper's comparison for VIM): the problem transcribed at the same K "
      "points into an NLP with exact first derivatives, solved by Ipopt (states and controls "
      "as variables) or by SQP (NLopt's SLSQP, the controls as variables)";
  entry.params = OptimalControlParams(init_planners);
  const auto shared_init = std::make_shared<const BaselinePlanners>(
      BaselinePlanners{std::move(init_planners), std::move(separated)});
  entry.params.push_back({"solver",
                          ParamType::kChoice,
                          "ipopt",
                          std::nullopt,
                          std::nullopt,
                          {"ipopt", "slsqp"},
                          "Ipopt (interior point, sparse, limited-memory Hessian) on states and "
                          "controls, or SLSQP (dense SQP, BFGS Hessian) on the controls: small "
                          "sizes only"});
  entry.params.push_back({"max_iterations",
                          ParamType::kInt,
                          "500",
                          1.0,
                          1e6,
                          {},
                          "iterations per constraint-generation round (SLSQP: evaluations)"});
  entry.params.push_back({"tolerance",
                          ParamType::kDouble,
                          "1e-6",
                          Exclusive(0.0),
                          1.0,
                          {},
                          "convergence tolerance (Ipopt's tol; SLSQP's relative change of Phi)"});
  entry.params.push_back(
      {"max_seconds",
       ParamType::kDouble,
       "60",
       1e-3,
       1e9,
       {},
       "time budget over all constraint-generation rounds, each round getting the rest (Ipopt: "
       "CPU time; SLSQP: wall time); stopped there, converged is false and the status says why"});
  entry.check = [](const sim::Scenario& scenario, const ParamValues& values) {
    OptimalControlPlanner::CheckParams(scenario, values);
    CheckDirectSize(scenario, OptimalControlPlanner::PlanSteps(scenario, values),
                    values.Choice("solver") == "slsqp");
  };
  entry.needs = OptimalControlNeeds;
  entry.make = [shared_init](const PlanningContext& context, const ParamValues& values) {
    OptimalControlPlanner::CheckParams(context.scenario(), values);
    DirectSettings settings;
    settings.max_iterations = values.Int("max_iterations");
    settings.tolerance = values.Double("tolerance");
    settings.max_seconds = values.Double("max_seconds");
    const bool slsqp = values.Choice("solver") == "slsqp";
    return std::make_unique<OptimalControlPlanner>(
        "direct", context, values,
        [settings, slsqp](const ControlProblem& problem, ControlPlan initial) {
          DirectResult r = slsqp ? SolveDirectSlsqp(problem, initial, settings)
                                 : SolveDirect(problem, initial, settings);
          OptimisedPlan plan;
          plan.controls = std::move(r.controls);
          plan.iterations = r.iterations;
          // The same test as vim's, at multipliers fitted to the plan (the solvers' own are
          // not in the augmented Lagrangian's form, or not handed out at all). A plan that
          // breaks the separation fails the test on that alone: no fit (one evaluation per
          // pair-step, ~30 s for paper_fig5's stacked sensors), Phi's own gradient.
          plan.tolerances = {};
          const bool apart = problem.MaxViolation(plan.controls) <= plan.tolerances.violation;
          plan.optimality = MeasureFirstOrderOptimality(
              problem, plan.controls,
              apart ? EstimateSeparationMultipliers(problem, plan.controls)
                    : SeparationMultipliers{});
          plan.multipliers = apart ? "least-squares fit on the pair-steps within 0.01 m of touching"
                                   : "none (the plan breaks the separation)";
          plan.converged = plan.optimality.Met(plan.tolerances);
          plan.solver_status = std::move(r.status);
          plan.objective_history = std::move(r.objective_history);
          return plan;
        },
        shared_init);
  };
  return entry;
}

}  // namespace trackcover::planners
