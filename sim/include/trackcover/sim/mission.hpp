#pragma once
// One closed-loop mission: initial positions and target tracks from the seed, the planner set
// up once, then the world stepped to Tf with everything recorded.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trackcover/sim/events.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_belief.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim {

struct MissionOptions {
  // Tracks flown (0: none, a planning-only flight); absent: the scenario's targets
  // (NumTargets). Track m follows TargetModelOf(m).
  std::optional<int> num_targets;
  // Keep a belief per target even when the planner does not use one (rendering), and record
  // its particles every `belief_stride` steps (0: never) in MissionRecord::beliefs.
  bool beliefs = false;
  int belief_stride = 0;
  // Called after each step with (steps done, total steps); for progress display only.
  std::function<void(int, int)> on_step;
};

// The beliefs' particles at one step (after that step's update; step 0: the prior).
struct BeliefSnapshot {
  int step = 0;
  double time = 0.0;
  std::vector<std::vector<Particle>> particles;  // [m]
};

struct MissionRecord {
  std::string planner;
  std::uint64_t seed = 0;
  std::vector<double> times;                                 // t_0 .. t_K
  std::vector<std::vector<Eigen::VectorXd>> vehicle_states;  // [k][i], k = 0..K
  std::vector<std::vector<Eigen::Vector2d>> controls;        // [k][i], u over step k, k = 0..K-1
  std::vector<TargetTrack> targets;
  std::vector<std::vector<Eigen::Vector2d>> target_positions;  // [k][m], k = 0..K
  std::vector<DetectionEvent> detections;
  std::vector<ContactEvent> contacts;
  std::optional<double> first_detection_time;  // of any target, false alarms aside
  std::vector<std::optional<double>> first_detection_by_target;  // [m]
  std::vector<int> detections_by_target;                         // [m], detection events
  int false_alarms = 0;
  std::vector<BeliefSnapshot> beliefs;  // every MissionOptions::belief_stride steps
  int clamped_controls = 0;
  int displaced_vehicle_steps = 0;
  double setup_seconds = 0.0;  // planner set-up (planning) time
  double wall_seconds = 0.0;   // the whole mission, set-up included
};

// Tracks come from MakeStream(seed, kStreamTargetTrack, m), starts from InitialPositions(seed);
// the world keeps beliefs when the planner uses them (Planner::UsesBelief) or options ask.
MissionRecord RunMission(const Scenario& scenario, Planner& planner, std::uint64_t seed,
                         const MissionOptions& options = {});

}  // namespace trackcover::sim
