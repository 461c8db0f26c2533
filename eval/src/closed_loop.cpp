#include "trackcover/eval/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/world.hpp"

namespace trackcover::eval {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <typename T>
void AddInto(std::vector<T>& total, const std::vector<T>& part) {
  total.resize(std::max(total.size(), part.size()));
  for (std::size_t k = 0; k < part.size(); ++k) total[k] += part[k];
}

template <typename T>
void Append(std::vector<T>& list, const std::vector<T>& more) {
  list.insert(list.end(), more.begin(), more.end());
}

// One mission's flown sensor positions and its target's positions, [k] for k = 0 .. K.
struct Mission {
  std::vector<std::vector<Eigen::Vector2d>> sensors;
  TrackPositions target;
  int contact_events = 0;
};

Mission Fly(const sim::Scenario& scenario, sim::World& world, sim::Planner& planner) {
  Mission mission;
  auto snapshot = [&] {
    std::vector<Eigen::Vector2d> row;
    row.reserve(world.state().vehicle_states.size());
    for (const Eigen::VectorXd& s : world.state().vehicle_states) row.push_back(s.head<2>());
    mission.sensors.push_back(std::move(row));
    mission.target.push_back(world.state().target_positions);
  };
  mission.sensors.reserve(scenario.NumSteps() + 1);
  mission.target.reserve(scenario.NumSteps() + 1);
  snapshot();
  while (!world.Done()) {
    mission.contact_events += static_cast<int>(world.Step(planner).contacts.size());
    snapshot();
  }
  return mission;
}

}  // namespace

PlannerOutcome FlyClosedLoop(const planners::PlanningContext& context,
                             const planners::PlannerEntry& entry, const sim::Scenario& scenario,
                             int num_targets) {
  const int steps = scenario.NumSteps();
  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : scenario.sensors) radii.push_back(sensor.fov_radius);
  const std::vector<Eigen::Vector2d> starts = sim::InitialPositions(scenario, scenario.seed);
  const planners::ParamValues values =
      planners::ValidateParams(entry.name, entry.params, scenario.planner.params);

  PlannerOutcome result;
  result.pd_sum.assign(steps, 0.0);
  result.detections.flights = static_cast<std::uint64_t>(num_targets);
  // Setup plans from the scenario and the starts alone, the same for every track: it runs once
  // and each mission flies a copy of the planner as set up. One that cannot be copied (Clone
  // gives nullptr) is set up again for every mission.
  std::unique_ptr<sim::Planner> prototype;
  for (int m = 0; m < num_targets; ++m) {
    sim::World world(scenario, starts, {ConditionTrack(scenario, scenario.seed, m)});
    const auto plan_start = Clock::now();
    std::unique_ptr<sim::Planner> planner = prototype ? prototype->Clone() : nullptr;
    if (!planner) {
      planner = entry.make(context, values);
      planner->Setup(scenario, world.state().vehicle_states);
      if (m == 0) prototype = planner->Clone();
    }
    result.plan_seconds += SecondsSince(plan_start);

    const auto fly_start = Clock::now();
    const Mission mission = Fly(scenario, world, *planner);
    result.fly_seconds += SecondsSince(fly_start);
    result.contact_events += mission.contact_events;

    const auto metric_start = Clock::now();
    DetectionRecord reports;
    const TrackCounts counts = CountTracks(mission.sensors, radii, mission.target, &reports);
    AddInto(result.counts.inside, counts.inside);
    AddInto(result.counts.detected, counts.detected);
    AddInto(result.counts.excess, counts.excess);
    Append(result.detections.first_report, reports.first_report);
    Append(result.detections.kept_steps, reports.kept_steps);
    std::vector<double> pd_sum;
    const sim::NetworkPositions flown(mission.sensors.begin() + 1, mission.sensors.end());
    result.objective +=
        context.WorldStepCoverage().Objective(flown, radii, nullptr, &pd_sum) / num_targets;
    for (int k = 0; k < steps; ++k) result.pd_sum[k] += pd_sum[k] / num_targets;
    for (int k = 1; k <= steps; ++k) {
      result.max_separation_violation =
          std::max(result.max_separation_violation,
                   planners::MaxSeparationViolation(mission.sensors[k], radii));
    }
    result.metric_seconds += SecondsSince(metric_start);
  }
  return result;
}

}  // namespace trackcover::eval
