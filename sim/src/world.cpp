#include "trackcover/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "physics.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::sim {

World::World(const Scenario& scenario, std::span<const Eigen::Vector2d> initial_positions,
             std::vector<TargetTrack> targets, const WorldOptions& options)
    : scenario_(scenario),
      seed_(options.seed.value_or(scenario.seed)),
      targets_(std::move(targets)) {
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
  for (const SensorSpec& sensor : scenario.sensors) {
    random_detections_ =
        random_detections_ || sensor.detection_probability < 1.0 || sensor.false_alarm_rate > 0.0;
  }
  if (options.beliefs) {
    // A planning-only flight (no track) keeps the scenario's targets' beliefs, which learn
    // from looks that never see them: a closed-loop planner flown without a target.
    const std::size_t believed = targets_.empty() ? scenario.NumTargets() : targets_.size();
    CheckBeliefResources(scenario_, static_cast<double>(believed));
    state_.beliefs.reserve(believed);
    for (std::size_t m = 0; m < believed; ++m) {
      state_.beliefs.emplace_back(scenario.TargetModelOf(static_cast<int>(m)), scenario.belief,
                                  MakeStream(seed_, kStreamBelief, m));
    }
  }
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
  observation.last_looks = state_.looks;
  observation.beliefs = state_.beliefs;
  observation.new_detection = std::any_of(state_.looks.begin(), state_.looks.end(),
                                          [](const Look& look) { return look.detected; });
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

  // 6. Detections (eq. 3, with the sensor model) as events, and each sensor's look.
  RecordDetections();
  // 7. The beliefs learn from the looks.
  UpdateBeliefs();
  return events_;
}

void World::RecordDetections() {
  const int n = scenario_.NumSensors();
  state_.looks.resize(n);
  for (int i = 0; i < n; ++i) {
    const SensorSpec& sensor = scenario_.sensors[i];
    Look& look = state_.looks[i];
    look.position = state_.vehicle_states[i].head<2>();
    look.radius = sensor.fov_radius;
    look.detection_probability = sensor.detection_probability;
    look.false_alarm_rate = sensor.false_alarm_rate;
    look.detected = false;
  }
  // One stream per step, and in it a fixed number of draws: one per (target, sensor) pair,
  // then per sensor its false alarms. The paper's Boolean model (pd 1, no false alarm) draws
  // nothing, so such runs are what they were before the sensor model existed.
  std::mt19937_64 rng;
  if (random_detections_) {
    rng = MakeStream(seed_, kStreamDetections, static_cast<std::uint64_t>(state_.step));
  }
  auto record = [&](int i, int target, const Eigen::Vector2d& where) {
    const DetectionEvent event{state_.step, state_.time, i, target, where};
    events_.detections.push_back(event);
    state_.detections.push_back(event);
    state_.looks[i].detected = true;
  };
  for (std::size_t m = 0; m < targets_.size(); ++m) {
    const Eigen::Vector2d& x = state_.target_positions[m];
    for (int i = 0; i < n; ++i) {
      const double u = random_detections_ ? UniformOpen01(rng) : 0.0;
      const double r = scenario_.sensors[i].fov_radius;
      if ((state_.looks[i].position - x).squaredNorm() <= r * r &&
          u < scenario_.sensors[i].detection_probability) {
        record(i, static_cast<int>(m), x);
      }
    }
  }
  if (!random_detections_) return;
  for (int i = 0; i < n; ++i) {
    const double rate = scenario_.sensors[i].false_alarm_rate;
    const int count = PoissonCount(rate, UniformOpen01(rng));
    const double r = scenario_.sensors[i].fov_radius;
    for (int f = 0; f < count; ++f) {
      // Uniform in the disk: radius r sqrt(u), angle 2 pi v.
      const double rho = r * std::sqrt(UniformOpen01(rng));
      const double phi = 2.0 * std::numbers::pi * UniformOpen01(rng);
      record(i, DetectionEvent::kFalseAlarm,
             state_.looks[i].position + rho * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    }
  }
}

void World::UpdateBeliefs() {
  if (state_.beliefs.empty()) return;
  for (TargetBelief& belief : state_.beliefs) belief.PredictTo(state_.time);
  sim::UpdateBeliefs(state_.beliefs, state_.looks);
}

}  // namespace trackcover::sim
