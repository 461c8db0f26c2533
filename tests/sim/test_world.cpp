#include <catch2/catch.hpp>
#include <cmath>

#include "support/scripted_planner.hpp"
#include "trackcover/sim/world.hpp"

using namespace trackcover;
using testing::ConstantPlanner;
using testing::SmallScenario;

TEST_CASE("without contacts the world follows the exact ZOH dynamics bit for bit", "[world]") {
  const sim::Scenario scenario = SmallScenario(2);
  const std::vector<Eigen::Vector2d> starts = {{20.0, 10.0}, {20.0, 40.0}};
  const std::vector<Eigen::Vector2d> u = {{0.3, 0.1}, {0.5, -0.2}};
  sim::World world(scenario, starts, {});
  ConstantPlanner planner(u);
  const sim::DiscreteDynamics d = sim::Discretize(scenario.sensors[0].dynamics, scenario.time_step);
  std::vector<Eigen::VectorXd> expected = {starts[0], starts[1]};
  while (!world.Done()) {
    const sim::StepEvents& events = world.Step(planner);
    CHECK(events.contacts.empty());
    for (int i = 0; i < 2; ++i) {
      expected[i] = d.ad * expected[i] + d.bd * u[i];
      REQUIRE(world.state().vehicle_states[i] == expected[i]);
    }
  }
  CHECK(world.state().step == scenario.NumSteps());
  CHECK(world.state().time == scenario.tf);
}

TEST_CASE("the planner observes t_k before the step; time advances by exact multiples", "[world]") {
  const sim::Scenario scenario = SmallScenario(1);
  const std::vector<Eigen::Vector2d> starts = {{50.0, 25.0}};
  sim::World world(scenario, starts, {});
  ConstantPlanner planner({{0.0, 0.0}});
  while (!world.Done()) world.Step(planner);
  REQUIRE(planner.observed_steps.size() == 100);
  for (int k = 0; k < 100; ++k) {
    CHECK(planner.observed_steps[k] == k);
    CHECK(planner.observed_times[k] == scenario.t0 + k * scenario.time_step);
  }
  CHECK_THROWS(world.Step(planner));
}

TEST_CASE("two vehicles driven into each other never interpenetrate", "[world][box2d]") {
  const sim::Scenario scenario = SmallScenario(2);
  const std::vector<Eigen::Vector2d> starts = {{30.0, 25.0}, {70.0, 25.001}};
  sim::World world(scenario, starts, {});
  ConstantPlanner planner({{1.0, 0.0}, {-1.0, 0.0}});  // head-on at full speed, 2 m per step
  int contact_events = 0;
  double min_distance = 1e9;
  while (!world.Done()) {
    const sim::StepEvents& events = world.Step(planner);
    for (const sim::ContactEvent& c : events.contacts) {
      if (c.other == 1) {
        CHECK(c.vehicle == 0);
        ++contact_events;
      }
    }
    const auto& s = world.state().vehicle_states;
    min_distance = std::min(min_distance, (s[0].head<2>() - s[1].head<2>()).norm());
  }
  CHECK(contact_events >= 1);
  // Hulls of 0.5 m: the centres stay 1 m apart up to Box2D's slop.
  CHECK(min_distance >= 1.0 - 0.02);
}

TEST_CASE("the region's boundary is a wall", "[world][box2d]") {
  const sim::Scenario scenario = SmallScenario(1, 20.0);
  const std::vector<Eigen::Vector2d> starts = {{90.0, 45.0}};
  sim::World world(scenario, starts, {});
  ConstantPlanner planner({{1.0, 1.0}});
  bool wall_contact = false;
  while (!world.Done()) {
    for (const sim::ContactEvent& c : world.Step(planner).contacts) {
      wall_contact = wall_contact || c.other == sim::ContactEvent::kWall;
    }
    const Eigen::VectorXd& s = world.state().vehicle_states[0];
    REQUIRE(s.x() <= scenario.region.x_max - 0.5 + 0.02);
    REQUIRE(s.y() <= scenario.region.y_max - 0.5 + 0.02);
  }
  CHECK(wall_contact);
}

TEST_CASE("detections are exactly the Boolean disk model at t_{k+1}", "[world]") {
  const sim::Scenario scenario = SmallScenario(3);
  sim::TargetTrack track;
  track.times = {0.0, 10.0};
  track.waypoints = {{0.0, 25.0}, {100.0, 25.0}};  // 10 m/s along y = 25
  track.headings = {0.0};
  track.speeds = {10.0};
  const std::vector<Eigen::Vector2d> starts = {{50.05, 29.0}, {20.0, 40.0}, {80.5, 25.0}};
  sim::World world(scenario, starts, {track});
  ConstantPlanner planner({{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}});
  std::vector<int> detected_steps_0, detected_steps_2;
  while (!world.Done()) {
    for (const sim::DetectionEvent& e : world.Step(planner).detections) {
      CHECK(e.sensor != 1);  // 15 m off the track, r = 5
      if (e.sensor == 0) detected_steps_0.push_back(e.step);
      if (e.sensor == 2) detected_steps_2.push_back(e.step);
    }
  }
  // The target is at x = k m after step k. Sensor 0 at (50.05, 29): |x - 50.05| <= 3 -> steps
  // 48..53. Sensor 2 at (80.5, 25): x in [75.5, 85.5] -> steps 76..85.
  REQUIRE(!detected_steps_0.empty());
  CHECK(detected_steps_0.front() == 48);
  CHECK(detected_steps_0.back() == 53);
  CHECK(detected_steps_0.size() == 6);
  CHECK(detected_steps_2.front() == 76);
  CHECK(detected_steps_2.back() == 85);
  CHECK(world.state().detections.size() == detected_steps_0.size() + detected_steps_2.size());
}

TEST_CASE("controls outside the bounds are clamped and counted", "[world]") {
  const sim::Scenario scenario = SmallScenario(1);
  const std::vector<Eigen::Vector2d> starts = {{50.0, 25.0}};
  sim::World world(scenario, starts, {});
  ConstantPlanner planner({{3.0, -0.5}});
  const sim::StepEvents& events = world.Step(planner);
  CHECK(events.clamped_controls == 1);
  CHECK(world.state().last_controls[0] == Eigen::Vector2d(1.0, -0.5));
  CHECK(world.state().vehicle_states[0].x() == Approx(51.0));
}
