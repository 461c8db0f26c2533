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
  for (int m = 0; m < options.num_targets; ++m) {
    std::mt19937_64 rng = MakeStream(seed, kStreamTargetTrack, static_cast<std::uint64_t>(m));
    tracks.push_back(SampleTrack(scenario.target, rng));
  }
  const std::vector<Eigen::Vector2d> starts = InitialPositions(scenario, seed);
  World world(scenario, starts, tracks);
  record.targets = std::move(tracks);

  planner.Setup(scenario, world.state().vehicle_states);
  record.setup_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const int steps = scenario.NumSteps();
  record.times.reserve(steps + 1);
  record.vehicle_states.reserve(steps + 1);
  record.controls.reserve(steps);
  record.target_positions.reserve(steps + 1);
  auto snapshot = [&] {
    record.times.push_back(world.state().time);
    record.vehicle_states.push_back(world.state().vehicle_states);
    record.target_positions.push_back(world.state().target_positions);
  };
  snapshot();
  while (!world.Done()) {
    const StepEvents& events = world.Step(planner);
    record.controls.push_back(world.state().last_controls);
    record.contacts.insert(record.contacts.end(), events.contacts.begin(), events.contacts.end());
    record.clamped_controls += events.clamped_controls;
    record.displaced_vehicle_steps += static_cast<int>(events.displaced_vehicles.size());
    if (!record.first_detection_time && !events.detections.empty()) {
      record.first_detection_time = events.detections.front().time;
    }
    snapshot();
    if (options.on_step) options.on_step(world.state().step, steps);
  }
  record.detections = world.state().detections;
  record.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return record;
}

}  // namespace trackcover::sim
