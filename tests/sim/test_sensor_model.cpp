// The world's sensor model: detection probability and false alarms drawn from their own stream
// in a fixed number of draws, each sensor's look, and the beliefs kept from them.
#include <catch2/catch.hpp>
#include <cmath>

#include "support/scripted_planner.hpp"
#include "support/workload.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/world.hpp"

using namespace trackcover;
using testing::ConstantPlanner;
using testing::SmallScenario;

namespace {

// A target standing at p over the whole horizon.
sim::TargetTrack StillTarget(const sim::Scenario& s, Eigen::Vector2d p) {
  sim::TargetTrack track;
  track.times = {s.t0, s.tf};
  track.waypoints = {p, p};
  track.headings = {0.0};
  track.speeds = {0.0};
  return track;
}

// Sensor 0 sits on target 0, sensor 1 on target 1; nobody moves (100 steps).
std::vector<sim::DetectionEvent> Fly(const sim::Scenario& s, std::uint64_t seed,
                                     std::vector<std::vector<sim::Look>>* looks = nullptr) {
  const std::vector<Eigen::Vector2d> starts = {{20.0, 20.0}, {60.0, 30.0}};
  sim::WorldOptions options;
  options.seed = seed;
  sim::World world(s, starts, {StillTarget(s, {21.0, 20.0}), StillTarget(s, {60.0, 32.0})},
                   options);
  ConstantPlanner planner({{0.0, 0.0}, {0.0, 0.0}});
  while (!world.Done()) {
    world.Step(planner);
    if (looks) looks->push_back(world.state().looks);
  }
  return world.state().detections;
}

bool SameEvent(const sim::DetectionEvent& a, const sim::DetectionEvent& b) {
  return a.step == b.step && a.sensor == b.sensor && a.target == b.target &&
         a.position == b.position;
}

}  // namespace

TEST_CASE("sensor model: pd = 1 without false alarms detects at every step inside the FoV",
          "[world][sensor_model]") {
  const sim::Scenario s = SmallScenario(2);
  std::vector<std::vector<sim::Look>> looks;
  const std::vector<sim::DetectionEvent> events = Fly(s, 1, &looks);
  REQUIRE(events.size() == 200);
  for (const sim::DetectionEvent& e : events) {
    CHECK(e.sensor == e.target);
    CHECK(e.position ==
          (e.target == 0 ? Eigen::Vector2d(21.0, 20.0) : Eigen::Vector2d(60.0, 32.0)));
  }
  for (const auto& step : looks) {
    REQUIRE(step.size() == 2);
    CHECK(step[0].detected);
    CHECK(step[1].position == Eigen::Vector2d(60.0, 30.0));
    CHECK(step[1].radius == 5.0);
  }
  // The seed draws nothing in the Boolean model.
  const std::vector<sim::DetectionEvent> other = Fly(s, 2);
  REQUIRE(other.size() == events.size());
  for (std::size_t k = 0; k < events.size(); ++k) CHECK(SameEvent(events[k], other[k]));
}

TEST_CASE("sensor model: detections with probability pd, from draws fixed per (target, sensor)",
          "[world][sensor_model]") {
  sim::Scenario s = SmallScenario(2);
  s.sensors[0].detection_probability = 0.3;
  s.sensors[1].detection_probability = 0.8;
  const int seeds = testing::FullOrSlice(8, 2);  // 100 steps per sensor each
  int hits[2] = {0, 0};
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto events = Fly(s, seed);
    for (const sim::DetectionEvent& e : events) ++hits[e.sensor];
    // Same seed, same events; another pd for sensor 0 leaves sensor 1's draws where they were.
    const auto again = Fly(s, seed);
    REQUIRE(again.size() == events.size());
    for (std::size_t k = 0; k < events.size(); ++k) CHECK(SameEvent(events[k], again[k]));
    sim::Scenario changed = s;
    changed.sensors[0].detection_probability = 0.9;
    std::vector<sim::DetectionEvent> ones, changed_ones;
    for (const auto& e : events) {
      if (e.sensor == 1) ones.push_back(e);
    }
    for (const auto& e : Fly(changed, seed)) {
      if (e.sensor == 1) changed_ones.push_back(e);
    }
    REQUIRE(ones.size() == changed_ones.size());
    for (std::size_t k = 0; k < ones.size(); ++k) CHECK(SameEvent(ones[k], changed_ones[k]));
  }
  const double n = 100.0 * seeds;
  CHECK(std::abs(hits[0] / n - 0.3) < 4.0 * std::sqrt(0.3 * 0.7 / n));
  CHECK(std::abs(hits[1] / n - 0.8) < 4.0 * std::sqrt(0.8 * 0.2 / n));
}

TEST_CASE("sensor model: Poisson false alarms, uniform in the FoV, reported as looks",
          "[world][sensor_model]") {
  sim::Scenario s = SmallScenario(2);
  s.sensors[0].detection_probability = 0.0;  // only false alarms from sensor 0
  s.sensors[0].false_alarm_rate = 0.4;
  const int seeds = testing::FullOrSlice(10, 3);
  int count = 0;
  double mean_r2 = 0.0;
  int steps_with_report = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<std::vector<sim::Look>> looks;
    for (const sim::DetectionEvent& e : Fly(s, seed, &looks)) {
      if (e.sensor != 0) continue;
      REQUIRE(e.target == sim::DetectionEvent::kFalseAlarm);
      const double r2 = (e.position - Eigen::Vector2d(20.0, 20.0)).squaredNorm();
      CHECK(r2 <= 25.0);
      mean_r2 += r2;
      ++count;
    }
    for (const auto& step : looks) steps_with_report += step[0].detected ? 1 : 0;
  }
  const double steps = 100.0 * seeds;
  // Mean 0.4 per step (variance 0.4); uniform in the disk: E|x - s|^2 = r^2 / 2 = 12.5 (var
  // r^4 / 12).
  CHECK(std::abs(count / steps - 0.4) < 4.0 * std::sqrt(0.4 / steps));
  CHECK(std::abs(mean_r2 / count - 12.5) < 4.0 * std::sqrt(625.0 / 12.0 / count));
  // A look reports when at least one false alarm came: 1 - e^-0.4.
  const double p = 1.0 - std::exp(-0.4);
  CHECK(std::abs(steps_with_report / steps - p) < 4.0 * std::sqrt(p * (1.0 - p) / steps));
}

TEST_CASE("sensor model: Poisson counts by inversion", "[sensor_model]") {
  CHECK(sim::PoissonCount(0.0, 0.999) == 0);
  CHECK(sim::PoissonCount(1.0, 0.3) == 0);  // P(0) = e^-1 = 0.368
  CHECK(sim::PoissonCount(1.0, 0.5) == 1);  // P(<= 1) = 0.736
  CHECK(sim::PoissonCount(1.0, 0.9) == 2);  // P(<= 2) = 0.920
  CHECK(sim::PoissonCount(10.0, 1.0 - 1e-16) > 20);
}

namespace {

// Reads the beliefs it is shown, and asks for them.
class BeliefPlanner : public ConstantPlanner {
 public:
  using ConstantPlanner::ConstantPlanner;
  bool UsesBelief() const override { return true; }
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    ConstantPlanner::Act(observation, controls);
    beliefs_seen.push_back(observation.beliefs.size());
    looks_seen.push_back(observation.last_looks.size());
    if (!observation.beliefs.empty()) {
      times.push_back(observation.beliefs[0].Time());
      in_fov.push_back(observation.beliefs[0].ProbabilityInDisk({50.0, 25.0}, 5.0));
    }
  }
  std::vector<std::size_t> beliefs_seen, looks_seen;
  std::vector<double> times, in_fov;
};

}  // namespace

TEST_CASE("sensor model: the mission keeps beliefs for planners that use them",
          "[world][sensor_model][belief]") {
  sim::Scenario s = SmallScenario(1);
  s.belief.particles = 500;
  // The target (5 m/s along +x from x = 10) passes the still sensor at (50, 25) at ~8 s.
  s.sensors[0].initial_position = Eigen::Vector2d(50.0, 25.0);
  BeliefPlanner planner({{0.0, 0.0}});
  sim::MissionOptions options;
  options.belief_stride = 25;
  const sim::MissionRecord record = sim::RunMission(s, planner, 3, options);
  REQUIRE(planner.beliefs_seen.size() == 100);
  CHECK(planner.beliefs_seen.front() == 1);
  CHECK(planner.looks_seen.front() == 0);  // no look before the first step
  CHECK(planner.looks_seen.back() == 1);
  for (std::size_t k = 0; k < planner.times.size(); ++k) {
    CHECK(planner.times[k] == Approx(0.1 * k).margin(1e-12));
  }
  // The empty look (pd = 1) just before the first detection leaves no mass in the FoV; the
  // detection puts all of it there.
  REQUIRE(record.first_detection_time);
  const int first = static_cast<int>(std::lround(*record.first_detection_time / 0.1));
  REQUIRE(first > 1);
  CHECK(planner.in_fov[first - 1] == 0.0);
  CHECK(planner.in_fov[first] == Approx(1.0).epsilon(1e-12));
  CHECK(record.first_detection_by_target.size() == 1);
  CHECK(record.detections_by_target[0] == static_cast<int>(record.detections.size()));
  REQUIRE(record.beliefs.size() == 5);  // steps 0, 25, 50, 75, 100
  CHECK(record.beliefs[1].step == 25);
  CHECK(record.beliefs[1].particles.at(0).size() == 500);
  // A planner that does not ask is shown none.
  ConstantPlanner plain({{0.0, 0.0}});
  const sim::MissionRecord without = sim::RunMission(s, plain, 3);
  CHECK(without.beliefs.empty());
  CHECK(without.detections.size() == record.detections.size());
}
