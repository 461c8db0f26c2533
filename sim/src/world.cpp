#include "trackcover/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics.hpp"

namespace trackcover::sim {

World::World(const Scenario& scenario, std::span<const Eigen::Vector2d> initial_positions,
             std::vector<TargetTrack> targets)
    : scenario_(scenario), targets_(std::move(targets)) {
  const int n = scenario.NumSensors();
  if (static_cast<int>(initial_positions.size()) != n) {
    throw std::invalid_argument("World: one initial position per sensor is required");
  }
  std::vector<double> hull_radii;
  hull_radii.reserve(n);
  state_.vehicle_states.reserve(n);
  for (int i = 0; i < n; ++i) {
    const SensorSpec& sensor = scenario.sensors[i];
    discrete_.push_back(Discretize(sensor.dynamics, scenario.time_step));
    Eigen::VectorXd s = Eigen::VectorXd::Zero(sensor.dynamics.StateDim());
    s.head<2>() = initial_positions[i];
    state_.vehicle_states.push_back(std::move(s));
    hull_radii.push_back(sensor.hull_radius);
  }
  state_.step = 0;
  state_.time = scenario.t0;
  state_.last_controls.assign(n, Eigen::Vector2d::Zero());
  for (const TargetTrack& track : targets_)
    state_.target_positions.push_back(track.PositionAt(scenario.t0));
  controls_.assign(n, Eigen::Vector2d::Zero());
  planned_next_.assign(n, Eigen::Vector2d::Zero());
  positions_before_.assign(n, Eigen::Vector2d::Zero());
  physics_ = std::make_unique<PhysicsWorld>(scenario.region, hull_radii, initial_positions);
}

World::~World() = default;

const StepEvents& World::Step(Planner& planner) {
  if (Done()) throw std::logic_error("World::Step called after the horizon's last step");
  events_.detections.clear();
  events_.contacts.clear();
  events_.displaced_vehicles.clear();
  events_.clamped_controls = 0;
  const int n = scenario_.NumSensors();

  // 1. The planner observes and acts.
  Observation observation;
  observation.step = state_.step;
  observation.time = state_.time;
  observation.vehicle_states = state_.vehicle_states;
  observation.detections_so_far = state_.detections;
  std::fill(controls_.begin(), controls_.end(), Eigen::Vector2d::Zero());
  planner.Act(observation, controls_);
  for (Eigen::Vector2d& u : controls_) {
    for (int c = 0; c < 2; ++c) {
      if (!(u[c] >= -1.0 && u[c] <= 1.0)) {  // NaN counts as out of bounds too
        ++events_.clamped_controls;
        u[c] = std::isnan(u[c]) ? 0.0 : std::clamp(u[c], -1.0, 1.0);
      }
    }
  }

  // 2. Vehicle dynamics, exact ZOH.
  std::vector<Eigen::Vector2d>& from = positions_before_;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd& s = state_.vehicle_states[i];
    from[i] = s.head<2>();
    s = discrete_[i].ad * s + discrete_[i].bd * controls_[i];
    planned_next_[i] = s.head<2>();
  }

  // 3. Box2D resolves contacts. 4. Contact-resolved positions written back.
  const int next_step = state_.step + 1;
  const double next_time = scenario_.TimeAt(next_step);
  physics_->Advance(from, planned_next_, scenario_.time_step, next_step, next_time, events_);
  for (int i : events_.displaced_vehicles) {
    Eigen::VectorXd& s = state_.vehicle_states[i];
    s.head<2>() = planned_next_[i];
    if (scenario_.sensors[i].dynamics.kind == DynamicsKind::kDoubleIntegrator) {
      s.segment<2>(2) = (planned_next_[i] - from[i]) / scenario_.time_step;  // realised velocity
    }
  }
  state_.last_controls = controls_;

  // 5. Targets advance.
  state_.step = next_step;
  state_.time = next_time;
  for (std::size_t m = 0; m < targets_.size(); ++m) {
    state_.target_positions[m] = targets_[m].PositionAt(next_time);
  }

  // 6. Detections (eq. 3) as events.
  RecordDetections();
  return events_;
}

void World::RecordDetections() {
  const int n = scenario_.NumSensors();
  for (std::size_t m = 0; m < targets_.size(); ++m) {
    const Eigen::Vector2d& x = state_.target_positions[m];
    for (int i = 0; i < n; ++i) {
      const double r = scenario_.sensors[i].fov_radius;
      if ((state_.vehicle_states[i].head<2>() - x).squaredNorm() <= r * r) {
        const DetectionEvent event{state_.step, state_.time, i, static_cast<int>(m)};
        events_.detections.push_back(event);
        state_.detections.push_back(event);
      }
    }
  }
}

}  // namespace trackcover::sim
