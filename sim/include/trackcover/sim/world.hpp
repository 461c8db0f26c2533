#pragma once
// The discrete-time world. Each Step runs a fixed phase order:
//   1. the planner observes and acts      5. targets advance to t_{k+1}
//   2. vehicle dynamics (exact ZOH)       6. detections (true ones and false alarms) recorded
//   3. Box2D resolves contacts               as per-step events, and each sensor's look
//   4. state written back from Box2D      7. the beliefs (if kept) predicted and updated
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "trackcover/sim/events.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_belief.hpp"
#include "trackcover/sim/target_model.hpp"
#include "trackcover/sim/vehicle.hpp"

namespace trackcover::sim {

class PhysicsWorld;  // Box2D adapter, private to sim

struct WorldOptions {
  // Keep a particle belief per target (scenario.belief, stream kStreamBelief index m), updated
  // with every look and shown to the planner in Observation.beliefs.
  bool beliefs = false;
  // The seed of the detection draws (kStreamDetections, index: step) and the beliefs; absent:
  // the scenario's.
  std::optional<std::uint64_t> seed;
};

// Everything a step changes.
struct WorldState {
  int step = 0;
  double time = 0.0;
  std::vector<Eigen::VectorXd> vehicle_states;  // position = first two components
  std::vector<Eigen::Vector2d> last_controls;   // u applied over the previous step
  std::vector<Eigen::Vector2d> target_positions;
  std::vector<DetectionEvent> detections;  // all so far, in step order
  std::vector<Look> looks;                 // each sensor's report at the end of the last step
  std::vector<TargetBelief> beliefs;       // one per target, if kept (WorldOptions::beliefs)
};

class World {
 public:
  // `scenario` must outlive the world. Targets may be empty (a planning-only flight); target
  // m's belief, if kept, is of scenario.TargetModelOf(m) (with no target: the scenario's
  // NumTargets() beliefs, which every look finds empty).
  World(const Scenario& scenario, std::span<const Eigen::Vector2d> initial_positions,
        std::vector<TargetTrack> targets, const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldState& state() const { return state_; }
  const Scenario& scenario() const { return scenario_; }
  const std::vector<TargetTrack>& targets() const { return targets_; }
  bool Done() const { return state_.step >= scenario_.NumSteps(); }

  // The planner is set up by the caller (Mission) before the first step.
  const StepEvents& Step(Planner& planner);
  const StepEvents& last_events() const { return events_; }

 private:
  void RecordDetections();
  void UpdateBeliefs();

  const Scenario& scenario_;
  std::uint64_t seed_ = 0;
  bool random_detections_ = false;  // some sensor has pd < 1 or false alarms: draws are made
  std::vector<DiscreteDynamics> discrete_;  // per vehicle, at the world time step
  std::vector<TargetTrack> targets_;
  WorldState state_;
  StepEvents events_;
  std::vector<Eigen::Vector2d> controls_;      // scratch, reused every step
  std::vector<Eigen::Vector2d> planned_next_;  // positions the dynamics asked for
  std::vector<Eigen::Vector2d> positions_before_;
  std::unique_ptr<PhysicsWorld> physics_;
};

}  // namespace trackcover::sim
