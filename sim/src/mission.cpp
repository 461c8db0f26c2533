#include "trackcover/sim/mission.hpp"

#include <chrono>

#include "trackcover/sim/random.hpp"
#include "trackcover/sim/world.hpp"

namespace trackcover::sim {

MissionRecord RunMission(const Scenario& scenario, Planner& planner, std::uint64_t seed,
                         const MissionOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  MissionRecord record;
  record.planner = planner.Name();
  record.seed = seed;

  std::vector<TargetTrack> tracks;
  const int num_targets = options.num_targets.value_or(scenario.NumTargets());
  for (int m = 0; m < num_targets; ++m) {
    std::mt19937_64 rng = MakeStream(seed, kStreamTargetTrack, static_cast<std::uint64_t>(m));
    tracks.push_back(SampleTrack(scenario.TargetModelOf(m), rng));
  }
  const std::vector<Eigen::Vector2d> starts = InitialPositions(scenario, seed);
  WorldOptions world_options;
  world_options.seed = seed;
  world_options.beliefs = planner.UsesBelief() || options.beliefs || options.belief_stride > 0;
  World world(scenario, starts, tracks, world_options);
  record.targets = std::move(tracks);
  record.first_detection_by_target.assign(record.targets.size(), std::nullopt);
  record.detections_by_target.assign(record.targets.size(), 0);

  planner.Setup(scenario, world.state().vehicle_states);
  record.setup_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const int steps = scenario.NumSteps();
  record.times.reserve(steps + 1);
  record.vehicle_states.reserve(steps + 1);
  record.controls.reserve(steps);
  record.target_positions.reserve(steps + 1);
  auto snapshot = [&] {
    const WorldState& state = world.state();
    record.times.push_back(state.time);
    record.vehicle_states.push_back(state.vehicle_states);
    record.target_positions.push_back(state.target_positions);
    if (options.belief_stride > 0 && state.step % options.belief_stride == 0) {
      BeliefSnapshot beliefs{state.step, state.time, {}};
      for (const TargetBelief& b : state.beliefs) {
        beliefs.particles.emplace_back(b.Particles().begin(), b.Particles().end());
      }
      record.beliefs.push_back(std::move(beliefs));
    }
  };
  snapshot();
  while (!world.Done()) {
    const StepEvents& events = world.Step(planner);
    record.controls.push_back(world.state().last_controls);
    record.contacts.insert(record.contacts.end(), events.contacts.begin(), events.contacts.end());
    record.clamped_controls += events.clamped_controls;
    record.displaced_vehicle_steps += static_cast<int>(events.displaced_vehicles.size());
    for (const DetectionEvent& e : events.detections) {
      if (e.target == DetectionEvent::kFalseAlarm) {
        ++record.false_alarms;
        continue;
      }
      if (!record.first_detection_time) record.first_detection_time = e.time;
      if (!record.first_detection_by_target[e.target]) {
        record.first_detection_by_target[e.target] = e.time;
      }
      ++record.detections_by_target[e.target];
    }
    snapshot();
    if (options.on_step) options.on_step(world.state().step, steps);
  }
  record.detections = world.state().detections;
  record.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return record;
}

}  // namespace trackcover::sim
