#include "trackcover/eval/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/random.hpp"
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

// One mission's flown sensor positions and its targets', [k] for k = 0 .. K, and what the
// sensors reported.
struct Mission {
  std::vector<std::vector<Eigen::Vector2d>> sensors;
  TrackPositions targets;
  std::vector<sim::DetectionEvent> detections;
  int contact_events = 0;
};

Mission Fly(const sim::Scenario& scenario, sim::World& world, sim::Planner& planner) {
  Mission mission;
  auto snapshot = [&] {
    std::vector<Eigen::Vector2d> row;
    row.reserve(world.state().vehicle_states.size());
    for (const Eigen::VectorXd& s : world.state().vehicle_states) row.push_back(s.head<2>());
    mission.sensors.push_back(std::move(row));
    mission.targets.push_back(world.state().target_positions);
  };
  mission.sensors.reserve(scenario.NumSteps() + 1);
  mission.targets.reserve(scenario.NumSteps() + 1);
  snapshot();
  while (!world.Done()) {
    mission.contact_events += static_cast<int>(world.Step(planner).contacts.size());
    snapshot();
  }
  mission.detections = world.state().detections;
  return mission;
}

// The first step each of `targets` targets was reported (0: never), and the false alarms.
DetectionRecord Reports(const std::vector<sim::DetectionEvent>& detections, int targets) {
  DetectionRecord record;
  record.first_report.assign(targets, 0);
  record.flights = 1;
  for (const sim::DetectionEvent& e : detections) {  // in step order
    if (e.target == sim::DetectionEvent::kFalseAlarm) {
      ++record.false_detections;
    } else if (record.first_report[e.target] == 0) {
      record.first_report[e.target] = static_cast<std::uint64_t>(e.step);
    }
  }
  return record;
}

}  // namespace

std::uint64_t MissionSeed(std::uint64_t condition_seed, int mission) {
  return sim::MakeStream(condition_seed, sim::kStreamMission,
                         static_cast<std::uint64_t>(mission))();
}

PlannerOutcome FlyClosedLoop(const planners::PlanningContext& context,
                             const planners::PlannerEntry& entry, const sim::Scenario& scenario,
                             int num_missions) {
  const int steps = scenario.NumSteps();
  const int per_mission = scenario.NumTargets();
  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : scenario.sensors) radii.push_back(sensor.fov_radius);
  const std::vector<Eigen::Vector2d> starts = sim::InitialPositions(scenario, scenario.seed);
  const planners::ParamValues values =
      planners::ValidateParams(entry.name, entry.params, scenario.planner.params);

  PlannerOutcome result;
  result.pd_sum.assign(steps, 0.0);
  result.detections.flights = static_cast<std::uint64_t>(num_missions);
  // Setup plans from the scenario and the starts alone, the same for every mission: it runs
  // once and each mission flies a copy of the planner as set up. One that cannot be copied
  // (Clone gives nullptr) is set up again for every mission.
  const auto plan_start = Clock::now();
  const std::vector<Eigen::VectorXd> initial_states =
      sim::World(scenario, starts, {}).state().vehicle_states;
  auto set_up = [&] {
    std::unique_ptr<sim::Planner> planner = entry.make(context, values);
    planner->Setup(scenario, initial_states);
    return planner;
  };
  std::unique_ptr<sim::Planner> prototype = set_up();
  std::unique_ptr<sim::Planner> spare = prototype->Clone();  // mission 0's
  const bool copies = spare != nullptr;
  if (!copies) spare = std::move(prototype);
  result.plan_seconds += SecondsSince(plan_start);
  for (int m = 0; m < num_missions; ++m) {
    std::vector<sim::TargetTrack> tracks;
    for (int j = 0; j < per_mission; ++j) {
      tracks.push_back(ConditionTrack(scenario, scenario.seed, m * per_mission + j));
    }
    const auto mission_start = Clock::now();
    std::unique_ptr<sim::Planner> planner =
        spare ? std::move(spare) : (copies ? prototype->Clone() : set_up());
    result.plan_seconds += SecondsSince(mission_start);

    const auto fly_start = Clock::now();
    sim::WorldOptions options;
    options.beliefs = planner->UsesBelief();
    options.seed = MissionSeed(scenario.seed, m);
    sim::World world(scenario, starts, std::move(tracks), options);
    const Mission mission = Fly(scenario, world, *planner);
    result.fly_seconds += SecondsSince(fly_start);
    result.contact_events += mission.contact_events;

    const auto metric_start = Clock::now();
    DetectionRecord reports = Reports(mission.detections, per_mission);
    const TrackCounts counts = CountTracks(mission.sensors, radii, mission.targets, &reports);
    AddInto(result.counts.inside, counts.inside);
    AddInto(result.counts.detected, counts.detected);
    AddInto(result.counts.excess, counts.excess);
    Append(result.detections.first_report, reports.first_report);
    Append(result.detections.kept_steps, reports.kept_steps);
    result.detections.false_detections += reports.false_detections;
    std::vector<double> pd_sum;
    const sim::NetworkPositions flown(mission.sensors.begin() + 1, mission.sensors.end());
    result.objective +=
        context.WorldStepCoverage().Objective(flown, radii, nullptr, &pd_sum) / num_missions;
    for (int k = 0; k < steps; ++k) result.pd_sum[k] += pd_sum[k] / num_missions;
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
