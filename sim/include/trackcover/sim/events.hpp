#pragma once
// Per-step events: transient, produced by one World::Step and replaced by the next.
#include <Eigen/Core>
#include <vector>

namespace trackcover::sim {

// Sensor `sensor` reports a detection at the end of step `step`: target `target` is inside its
// FoV (eq. 3; with detection_probability < 1 only when the detection draw says so), or, with
// target = kFalseAlarm, a false detection at a uniform point of the FoV.
struct DetectionEvent {
  static constexpr int kFalseAlarm = -1;
  int step = 0;  // the step that ended at `time` (1..K)
  double time = 0.0;
  int sensor = 0;
  int target = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the target's, or the false alarm's
};

// Two hulls (or a hull and the region's wall) started touching during step `step`.
struct ContactEvent {
  static constexpr int kWall = -1;
  int step = 0;
  double time = 0.0;
  int vehicle = 0;
  int other = kWall;  // another vehicle's index, or kWall
};

struct StepEvents {
  std::vector<DetectionEvent> detections;
  std::vector<ContactEvent> contacts;
  // Vehicles whose position Box2D changed this step (a contact pushed them off their plan).
  std::vector<int> displaced_vehicles;
  int clamped_controls = 0;  // control components a planner asked outside [-1, 1]
};

}  // namespace trackcover::sim
