#include "trackcover/render/frame_state.hpp"

#include <algorithm>

namespace trackcover::render {

FrameState MakeFrameState(const sim::Scenario& scenario, const sim::MissionRecord& record, int step,
                          FrameExtras extras) {
  FrameState state;
  state.scenario = scenario.name;
  state.planner = record.planner;
  state.region = scenario.region;
  const int last = static_cast<int>(record.vehicle_states.size()) - 1;
  if (last < 0) return state;
  const int k = std::clamp(step, 0, last);
  state.step = k;
  state.time = k < static_cast<int>(record.times.size()) ? record.times[k] : scenario.TimeAt(k);
  state.density = std::move(extras.density);

  const int n = static_cast<int>(record.vehicle_states[k].size());
  state.vehicles.resize(n);
  for (int i = 0; i < n; ++i) {
    VehicleView& v = state.vehicles[i];
    v.position = record.vehicle_states[k][i].head<2>();
    v.fov_radius = i < scenario.NumSensors() ? scenario.sensors[i].fov_radius : 1.0;
    v.trail.reserve(k + 1);
    for (int s = 0; s <= k; ++s) v.trail.push_back(record.vehicle_states[s][i].head<2>());
    if (i < static_cast<int>(extras.planned_paths.size())) {
      const std::vector<Eigen::Vector2d>& path = extras.planned_paths[i];
      const auto from =
          path.size() == record.vehicle_states.size() ? path.begin() + k : path.begin();
      v.planned.assign(from, path.end());
    }
  }

  const int m =
      record.target_positions.empty()
          ? 0
          : static_cast<int>(record
                                 .target_positions[std::min(
                                     k, static_cast<int>(record.target_positions.size()) - 1)]
                                 .size());
  state.targets.resize(m);
  for (int j = 0; j < m; ++j) {
    TargetView& t = state.targets[j];
    const int kt = std::min(k, static_cast<int>(record.target_positions.size()) - 1);
    t.position = record.target_positions[kt][j];
    t.track.reserve(kt + 1);
    for (int s = 0; s <= kt; ++s) t.track.push_back(record.target_positions[s][j]);
  }

  int marked_step = -1;
  std::vector<int> marked_targets;  // targets already marked at `marked_step`
  for (const sim::DetectionEvent& e : record.detections) {
    if (e.step > k) break;  // events are in step order
    if (e.step == k && e.sensor < n) state.vehicles[e.sensor].detecting = true;
    if (e.target == sim::DetectionEvent::kFalseAlarm) {
      state.false_alarms.push_back(e.position);
      continue;
    }
    ++state.detections_so_far;
    // One mark per step and target: several sensors seeing it at once mark the same spot.
    if (e.step != marked_step) {
      marked_step = e.step;
      marked_targets.clear();
    }
    if (std::find(marked_targets.begin(), marked_targets.end(), e.target) != marked_targets.end() ||
        e.step >= static_cast<int>(record.target_positions.size()) ||
        e.target >= static_cast<int>(record.target_positions[e.step].size())) {
      continue;
    }
    marked_targets.push_back(e.target);
    state.detections.push_back(record.target_positions[e.step][e.target]);
  }
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    state.false_alarm = state.false_alarm || sensor.false_alarm_rate > 0.0;
  }
  state.beliefs = !record.beliefs.empty();
  // Snapshots are in step order: the last one at or before k.
  const sim::BeliefSnapshot* shown = nullptr;
  for (const sim::BeliefSnapshot& b : record.beliefs) {
    if (b.step > k) break;
    shown = &b;
  }
  if (shown) {
    for (const std::vector<sim::Particle>& belief : shown->particles) {
      const double n_particles = static_cast<double>(belief.size());
      for (const sim::Particle& p : belief) {
        state.particles.push_back({p.position, static_cast<float>(p.weight * n_particles)});
      }
    }
  }
  for (const sim::ContactEvent& e : record.contacts) {
    if (e.step > k) break;
    if (e.step <= last && e.vehicle < n) {
      state.contacts.push_back(record.vehicle_states[e.step][e.vehicle].head<2>());
    }
  }
  return state;
}

}  // namespace trackcover::render
