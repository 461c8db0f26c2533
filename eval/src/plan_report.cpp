#include "trackcover/eval/plan_report.hpp"

#include "trackcover/sim/output_files.hpp"

namespace trackcover::eval {

std::string PlanJson(const sim::Scenario& scenario, const planners::FlownPlan& flown,
                     double precompute_seconds, double total_seconds) {
  // converged is exactly: both residuals within their tolerances, on the method's own plan.
  sim::JsonObject optimality;
  if (const auto& o = flown.report.optimality) {
    optimality.Add("stationarity", o->stationarity)
        .Add("stationarity_tolerance", o->stationarity_tolerance)
        .Add("stationarity_absolute", o->stationarity_absolute)
        .Add("separation_violation_m2", o->separation_violation_m2)
        .Add("separation_tolerance_m2", o->separation_tolerance_m2)
        .Add("multipliers", o->multipliers)
        .Add("stationarity_history", o->stationarity_history);
  }
  sim::JsonObject json;
  json.Add("scenario", scenario.name)
      .Add("planner", scenario.planner.name)
      .Add("seed", static_cast<unsigned long long>(scenario.seed))
      .Add("n", scenario.NumSensors())
      .Add("K", scenario.NumSteps())
      .Add("objective", flown.objective)
      .Add("iterations", flown.report.iterations)
      // null where the planner has no optimality test (the baselines): nothing to pass.
      .AddRaw("converged", !flown.report.optimality ? "null"
                           : flown.report.converged ? "true"
                                                    : "false")
      .Add("solver_status", flown.report.solver_status)
      .Add("fallback", flown.report.fallback)
      .Add("start", flown.report.start)
      .Add("optimised_objective", flown.report.optimised_objective)
      .AddRaw("optimality", flown.report.optimality ? optimality.Text(false) : "null")
      .Add("imposed_separation_violation_m2", flown.report.max_constraint_violation)
      .Add("flown_separation_violation_m2", flown.max_separation_violation)
      .Add("flown_separation_violation_once_apart_m2", flown.separation_violation_once_apart)
      .Add("flown_pairs_never_apart", flown.pairs_never_apart)
      .Add("contact_events", flown.contact_events)
      .Add("objective_history", flown.report.objective_history)
      .Add("coverage_history", flown.report.coverage_history)
      .Add("violation_history", flown.report.violation_history)
      .Add("control_change_history", flown.report.control_change_history)
      .Add("wall_seconds",
           flown.report.plan_seconds > 0.0 ? flown.report.plan_seconds : flown.plan_seconds)
      .Add("precompute_seconds", precompute_seconds)
      .Add("total_seconds", total_seconds);
  return json.Text();
}

}  // namespace trackcover::eval
