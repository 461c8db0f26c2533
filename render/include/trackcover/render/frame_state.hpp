#pragma once
// One instant of a mission as the renderer sees it: plain positions and flags picked out of a
// MissionRecord. Pure, so frames are testable without GL.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "trackcover/render/density_grid.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::render {

struct VehicleView {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double fov_radius = 1.0;
  bool detecting = false;                // a detection event of this vehicle at this step
  bool highlighted = false;              // singled out (Fig. 5's arrow: the Fig. 6 sensor)
  std::vector<Eigen::Vector2d> trail;    // positions so far, oldest first, ending here
  std::vector<Eigen::Vector2d> planned;  // where it still means to go; empty if unknown
};

struct TargetView {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> track;  // positions so far, oldest first, ending here
};

// One particle of a target's belief; weight is relative to the belief's average (1 / N).
struct ParticleView {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  float weight = 1.0f;
};

struct FrameState {
  std::string scenario;
  std::string planner;
  double time = 0.0;
  int step = 0;
  sim::Region region;
  std::optional<DensityGrid> density;  // the target position's pdf at `time`
  std::vector<VehicleView> vehicles;
  std::vector<TargetView> targets;
  std::vector<Eigen::Vector2d> detections;    // target positions at detection events so far
  std::vector<Eigen::Vector2d> false_alarms;  // false detections so far, where they were
  std::vector<Eigen::Vector2d> contacts;      // vehicle positions at contact events so far
  int detections_so_far = 0;                  // true ones
  // The targets' beliefs at the latest recorded snapshot at or before `step`, all targets'
  // particles together (MissionRecord::beliefs; empty when none was kept).
  std::vector<ParticleView> particles;
  bool beliefs = false;      // the record has belief snapshots (the legend shows them)
  bool false_alarm = false;  // some sensor has a false-alarm rate (the legend shows them)
};

// What a record does not hold: the planner's intended paths (Planner::PlannedPath after the
// mission) and the pdf at this frame's time.
struct FrameExtras {
  // [i]: a path with K + 1 points is indexed by step and only its future part is shown; any
  // other length is shown whole.
  std::vector<std::vector<Eigen::Vector2d>> planned_paths;
  std::optional<DensityGrid> density;
};

// The state after `step` world steps (0..K, clamped).
FrameState MakeFrameState(const sim::Scenario& scenario, const sim::MissionRecord& record, int step,
                          FrameExtras extras = {});

}  // namespace trackcover::render
