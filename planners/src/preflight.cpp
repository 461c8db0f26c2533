#include "trackcover/planners/preflight.hpp"

#include <algorithm>
#include <set>

#include "trackcover/sim/resources.hpp"

namespace trackcover::planners {

ParamValues CheckBeforeWork(const PlannerRegistry& registry, const sim::Scenario& scenario,
                            const PreflightOptions& options) {
  // The name, the parameters and the planner's own checks (its construction-time ones too).
  ParamValues values = registry.Validate(scenario);
  const PlannerEntry& entry = *registry.Find(scenario.planner.name);
  PrecomputationNeeds needs = entry.needs ? entry.needs(scenario, values) : PrecomputationNeeds{};
  if (options.world_steps) needs.marginal_steps.push_back(scenario.NumSteps());
  // The memory of what will be precomputed, each table with the same check the context makes
  // when it builds it (context.cpp).
  for (const int steps : std::set<int>(needs.marginal_steps.begin(), needs.marginal_steps.end())) {
    sim::CheckMarginalTable(scenario, steps, options.threads, options.threads_option);
  }
  std::set<double> radii;
  for (const sim::SensorSpec& sensor : scenario.sensors) radii.insert(sensor.fov_radius);
  double field_bytes = 0.0;
  for (const int steps : std::set<int>(needs.field_steps.begin(), needs.field_steps.end())) {
    for (const double r : radii) field_bytes += sim::EstimateCoverageFieldBytes(scenario, steps, r);
    sim::CheckCoverageField(scenario, steps, field_bytes);
  }
  // The uniform starts of the scenario's seed, as the mission and the plan draw them.
  sim::InitialPositions(scenario, scenario.seed);
  return values;
}

}  // namespace trackcover::planners
