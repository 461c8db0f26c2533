#include "trackcover/eval/montecarlo.hpp"

#include <chrono>
#include <stdexcept>

#include "trackcover/planners/evaluation.hpp"

namespace trackcover::eval {

std::uint64_t ConditionSeed(std::uint64_t base_seed, int condition) {
  if (condition < 0) throw std::invalid_argument("negative condition index");
  return base_seed + static_cast<std::uint64_t>(condition);  // wraps mod 2^64 by definition
}

sim::Scenario ConditionScenario(const sim::Scenario& base, const std::string& planner,
                                std::uint64_t seed) {
  sim::Scenario scenario = base;
  scenario.seed = seed;
  if (scenario.planner.name != planner) {
    scenario.planner.name = planner;
    scenario.planner.params.clear();
    scenario.planner.where = sim::SourceLocation{"montecarlo --planners", 0, 0};
  }
  return scenario;
}

ConditionOutcome EvaluateCondition(const planners::PlanningContext& context,
                                   const planners::PlannerRegistry& registry,
                                   const MonteCarloSpec& spec, int condition) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  const sim::Scenario& base = context.scenario();
  ConditionOutcome outcome;
  outcome.condition = condition;
  outcome.seed = ConditionSeed(spec.base_seed, condition);

  const auto tracks_start = Clock::now();
  const TrackPositions targets = SampleTrackPositions(base, outcome.seed, spec.num_targets);
  outcome.track_seconds = seconds_since(tracks_start);

  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : base.sensors) radii.push_back(sensor.fov_radius);
  for (const std::string& name : spec.planners) {
    const planners::PlannerEntry* entry = registry.Find(name);
    if (entry == nullptr) throw std::invalid_argument("unknown planner '" + name + "'");
    const sim::Scenario scenario = ConditionScenario(base, name, outcome.seed);
    // A fresh planner per condition: no state leaks from one condition into the next.
    const auto make_start = Clock::now();
    std::unique_ptr<sim::Planner> planner = entry->make(
        context, planners::ValidateParams(name, entry->params, scenario.planner.params));
    const double make_seconds = seconds_since(make_start);
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, scenario);

    PlannerOutcome result;
    result.planner = name;
    result.pd_sum = flown.pd_sum;
    result.objective = flown.objective;
    result.max_separation_violation = flown.max_separation_violation;
    result.contact_events = flown.contact_events;
    result.plan_seconds = make_seconds + flown.plan_seconds;
    result.fly_seconds = flown.fly_seconds;
    const auto metric_start = Clock::now();
    result.counts = CountTracks(flown.positions, radii, targets);
    result.metric_seconds = seconds_since(metric_start);
    outcome.planners.push_back(std::move(result));
  }
  return outcome;
}

}  // namespace trackcover::eval
