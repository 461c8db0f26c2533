#pragma once
// What the user asked for: an immutable description of one mission set-up, loaded strictly
// from YAML (scenario_loader.hpp). Everything a step changes lives in WorldState instead.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackcover/sim/belief_settings.hpp"
#include "trackcover/sim/target_model.hpp"
#include "trackcover/sim/vehicle.hpp"

namespace trackcover::sim {

// Where a value came from, for error messages; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// Bad input: says where (file:line:column and the key path) and what was expected.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, std::string key_path, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

struct Region {
  double x_min = 0.0;
  double x_max = 1.0;
  double y_min = 0.0;
  double y_max = 1.0;
  double Width() const { return x_max - x_min; }
  double Height() const { return y_max - y_min; }
  bool Contains(const Eigen::Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
};

struct SensorSpec {
  double fov_radius = 5.0;   // r_i of the Boolean detection model (eq. 3)
  double hull_radius = 0.5;  // the vehicle's physical body in Box2D, not its FoV
  VehicleDynamics dynamics;
  // The sensor model: P(detection | target in the FoV) (1: the paper's Boolean eq. 3) and the
  // expected number of false detections per step, Poisson, uniform in the FoV.
  double detection_probability = 1.0;
  double false_alarm_rate = 0.0;
  // Explicit start; absent means drawn uniformly in the region from the run's seed.
  std::optional<Eigen::Vector2d> initial_position;
};

// A planner parameter exactly as written; the planner registry types and validates it.
struct PlannerParam {
  std::string key;
  std::string value;
  SourceLocation where;
};

struct PlannerSpec {
  std::string name = "grid";
  std::vector<PlannerParam> params;
  SourceLocation where;
};

// Belief/coverage grid settings; absent values are chosen from the scenario (coverage.hpp).
struct CoverageGridSpec {
  std::optional<double> cell_size;  // m
  std::optional<double> margin;     // m added around the region
};

// `count` iid targets of one Markov motion model.
struct TargetGroup {
  TargetModel model;
  int count = 1;
  std::string key_path = "target";  // where it was read ("target", "targets[1]"), for errors
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;
  std::uint64_t seed = 1;
  Region region;
  double t0 = 0.0;
  double tf = 1.0;
  double time_step = 0.1;
  // Non-empty (checked at load); one default group so that code building a scenario can fill
  // targets[0].model.
  std::vector<TargetGroup> targets = {TargetGroup{}};
  std::vector<SensorSpec> sensors;
  PlannerSpec planner;
  CoverageGridSpec coverage;
  BeliefSettings belief;  // the particle belief of each target, when a run keeps one
  // Where keys were read ("time_step", "sensors", "target.intervals[2]", ...), so that checks
  // after loading (resources.hpp) still point at the line to change.
  std::map<std::string, SourceLocation> locations;

  // The location of `key`, or of the file alone when it was not recorded.
  SourceLocation Where(const std::string& key) const;
  int NumSensors() const { return static_cast<int>(sensors.size()); }
  // Targets in all groups, in group order: target m belongs to the first group whose counts
  // reach past m.
  int NumTargets() const;
  int GroupOfTarget(int m) const;
  // The model of target m mod NumTargets(): sampled track m follows it, so M tracks of a
  // one-target scenario are M iid draws of its model and several targets' tracks cycle
  // through them.
  const TargetModel& TargetModelOf(int m) const;
  // K: the horizon is an integer number of world steps (checked at load).
  int NumSteps() const;
  double TimeAt(int step) const { return t0 + step * time_step; }
};

// Start positions: explicit ones as given, the rest drawn uniformly in the region (kept a hull
// radius inside the walls and clear of other hulls) from a stream of `seed`.
std::vector<Eigen::Vector2d> InitialPositions(const Scenario& scenario, std::uint64_t seed);

}  // namespace trackcover::sim
