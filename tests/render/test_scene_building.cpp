// Pure scene building: frame states from a record, the frame scene, ticks, colours, timing
// and the anti-aliasing geometry. No GL.
#include <catch2/catch.hpp>
#include <cmath>

#include "render_test_support.hpp"
#include "tessellate.hpp"
#include "trackcover/render/color.hpp"
#include "trackcover/render/figure_scenes.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/frame_timing.hpp"
#include "trackcover/render/plot_axes.hpp"

using namespace trackcover;
using namespace trackcover::render;

TEST_CASE("frame state: trails, detections and contacts up to the step", "[render][state]") {
  const sim::Scenario scenario = testing::SmallScenario();
  const sim::MissionRecord record = testing::SmallRecord();
  std::vector<std::vector<Eigen::Vector2d>> planned(2);
  for (int k = 0; k <= 4; ++k) planned[0].push_back({10.0 + 5.0 * k, 10.0});
  planned[1] = {{0, 0}, {1, 1}};  // not indexed by step: shown whole

  const FrameState s = MakeFrameState(scenario, record, 3, {planned, std::nullopt});
  CHECK(s.step == 3);
  CHECK(s.time == Approx(0.75));
  REQUIRE(s.vehicles.size() == 2);
  CHECK(s.vehicles[0].position.isApprox(Eigen::Vector2d(25, 10)));
  CHECK(s.vehicles[0].trail.size() == 4);
  CHECK(s.vehicles[0].trail.front().isApprox(Eigen::Vector2d(10, 10)));
  CHECK(s.vehicles[0].fov_radius == 8.0);
  CHECK(s.vehicles[0].planned.size() == 2);  // steps 3 and 4 are still ahead
  CHECK(s.vehicles[0].planned.front().isApprox(Eigen::Vector2d(25, 10)));
  CHECK(s.vehicles[1].planned.size() == 2);
  CHECK(s.vehicles[0].detecting);
  CHECK(s.vehicles[1].detecting);
  CHECK(s.detections_so_far == 3);
  REQUIRE(s.detections.size() == 2);  // one mark per step, two sensors at step 3
  CHECK(s.detections[0].isApprox(Eigen::Vector2d(50, 34)));
  REQUIRE(s.contacts.size() == 1);
  CHECK(s.contacts[0].isApprox(Eigen::Vector2d(15, 10)));
  REQUIRE(s.targets.size() == 1);
  CHECK(s.targets[0].track.size() == 4);
  CHECK(s.targets[0].position.isApprox(Eigen::Vector2d(50, 36)));

  const FrameState early = MakeFrameState(scenario, record, 2);
  CHECK_FALSE(early.vehicles[0].detecting);
  CHECK(early.vehicles[1].detecting);
  CHECK(early.detections_so_far == 1);
  CHECK(MakeFrameState(scenario, record, 99).step == 4);  // clamped to K
}

TEST_CASE("frame scene: one disk per vehicle, coloured by detection", "[render][scene]") {
  const sim::Scenario scenario = testing::SmallScenario();
  const FrameState state = MakeFrameState(scenario, testing::SmallRecord(), 2);
  const Scene scene = BuildFrameScene(state, 640, 360);
  CHECK(scene.width == 640);
  CHECK(scene.height == 360);
  const MapStyle style;
  int detecting = 0, idle = 0, texts = 0;
  const Mapping map = ComputeFrameLayout(640, 360, scenario.region).map;
  for (const Item& item : scene.items) {
    if (const auto* d = std::get_if<Disk>(&item)) {
      if (!map.pixels().Contains(d->center)) continue;  // the legend's samples
      if (d->fill.r == style.fov_detecting_fill.r && d->fill.a == style.fov_detecting_fill.a) {
        ++detecting;
        const Point p = map.ToPixel(20, 30);  // vehicle 1 at step 2
        CHECK(d->center.x == Approx(p.x));
        CHECK(d->center.y == Approx(p.y));
        CHECK(d->radius == Approx(8.0 * map.ScaleX()));
      }
      if (d->fill.r == style.fov_fill.r && d->fill.a == style.fov_fill.a) ++idle;
    }
    if (const auto* t = std::get_if<Text>(&item)) {
      texts += t->text.find("unit") != std::string::npos &&
               t->text.find("scripted") != std::string::npos &&
               t->text.find("t = 0.50 s") != std::string::npos;
    }
  }
  CHECK(detecting == 1);
  CHECK(idle == 1);
  CHECK(texts == 1);  // the title names scenario, planner and time
}

TEST_CASE("frame state and scene: belief particles and false alarms", "[render][state][belief]") {
  sim::Scenario scenario = testing::SmallScenario();
  scenario.sensors[0].false_alarm_rate = 0.1;
  sim::MissionRecord record = testing::SmallRecord();
  // A false alarm of sensor 0 at step 2; belief snapshots at steps 0 and 2 (two particles,
  // the second twice the average weight at step 2).
  record.detections.insert(record.detections.begin() + 1,
                           {2, 0.5, 0, sim::DetectionEvent::kFalseAlarm, {12.0, 14.0}});
  const auto particle = [](double x, double w) {
    sim::Particle p;
    p.position = {x, 30.0};
    p.weight = w;
    return p;
  };
  record.beliefs = {{0, 0.0, {{particle(40.0, 0.5), particle(60.0, 0.5)}}},
                    {2, 0.5, {{particle(45.0, 0.0), particle(55.0, 1.0)}}}};
  const FrameState s = MakeFrameState(scenario, record, 3);
  CHECK(s.detections_so_far == 3);  // false alarms apart
  REQUIRE(s.false_alarms.size() == 1);
  CHECK(s.false_alarms[0] == Eigen::Vector2d(12.0, 14.0));
  CHECK(s.false_alarm);
  CHECK(s.beliefs);
  REQUIRE(s.particles.size() == 2);  // the snapshot of step 2, the latest at or before 3
  CHECK(s.particles[1].position == Eigen::Vector2d(55.0, 30.0));
  CHECK(s.particles[1].weight == 2.0f);
  CHECK(MakeFrameState(scenario, record, 1).particles[0].weight == 1.0f);

  const Scene scene = BuildFrameScene(s, 640, 360);
  const Mapping map = ComputeFrameLayout(640, 360, scenario.region).map;
  const MapStyle style;
  int particles = 0, alarms = 0, legend_entries = 0;
  for (const Item& item : scene.items) {
    if (const auto* m = std::get_if<Marker>(&item)) {
      const bool on_map = map.pixels().Contains(m->center);
      if (m->shape == MarkerShape::kCircle && m->fill.r == style.particle.r && on_map) {
        ++particles;  // the zero-weight particle is not drawn
        const Point p = map.ToPixel(55.0, 30.0);
        CHECK(m->center.x == Approx(p.x));
      }
      if (m->shape == MarkerShape::kTriangle && on_map) ++alarms;
    }
    if (const auto* t = std::get_if<Text>(&item)) {
      legend_entries += t->text == "false alarm" || t->text == "belief particles";
    }
  }
  CHECK(particles == 1);
  CHECK(alarms == 1);
  CHECK(legend_entries == 2);
}

TEST_CASE("frame layout keeps the region's aspect ratio", "[render][scene]") {
  const sim::Region region{0, 600, -150, 300};
  const FrameLayout layout = ComputeFrameLayout(1280, 720, region);
  CHECK(layout.map.ScaleX() == Approx(layout.map.ScaleY()));
  const Point a = layout.map.ToPixel(0, 300);
  const Point b = layout.map.ToPixel(600, -150);
  CHECK(a.x == Approx(layout.map.pixels().x0));
  CHECK(a.y == Approx(layout.map.pixels().y0));
  CHECK(b.x == Approx(layout.map.pixels().x1));
  CHECK(b.y == Approx(layout.map.pixels().y1));
  CHECK(layout.map.pixels().x1 < layout.color_bar.x0);
  CHECK(layout.legend.x1 <= 1280);
}

TEST_CASE("nice ticks and their labels", "[render][axes]") {
  CHECK(NiceTicks(0, 600, 7) == std::vector<double>{0, 100, 200, 300, 400, 500, 600});
  const std::vector<double> y = NiceTicks(-150, 300, 6);
  CHECK(y.front() == Approx(-100));
  CHECK(y.back() == Approx(300));
  const std::vector<double> u = NiceTicks(-1.3, 1.3, 6);
  CHECK(std::find(u.begin(), u.end(), 0.0) != u.end());
  CHECK(std::find(u.begin(), u.end(), 1.0) != u.end());
  CHECK(NiceTicks(1, 1, 5).empty());
  CHECK(FormatTick(0.0, 0.5) == "0");
  CHECK(FormatTick(2.5, 0.5) == "2.5");
  CHECK(FormatTick(300, 100) == "300");
  CHECK(FormatTick(-0.5, 0.5) == "-0.5");
  CHECK(FormatTick(2e-4, 1e-4) == "0.0002");
  CHECK(FormatTick(2e-5, 1e-5) == "2e-05");
}

TEST_CASE("heat colours get brighter with the value", "[render][color]") {
  float previous = -1.0f;
  for (int i = 0; i <= 1000; ++i) {
    const float luma = testing::Luma(HeatColor(i / 1000.0));
    CHECK(luma > previous);
    previous = luma;
  }
  CHECK(testing::Luma(HeatColor(-3)) == testing::Luma(HeatColor(0)));
  CHECK(testing::Luma(HeatColor(7)) == testing::Luma(HeatColor(1)));
}

TEST_CASE("video frames map to world steps", "[render][timing]") {
  // 50 s at 30 fps over (0, 50] with dt = 0.1: 1500 frames, frame f at t = f / 30.
  const std::vector<int> steps = FrameSteps(0.0, 50.0, 0.1, 30.0);
  REQUIRE(steps.size() == 1500);
  CHECK(steps.front() == 0);   // t = 1/30 s -> round(0.33)
  CHECK(steps[2] == 1);        // t = 0.1 s
  CHECK(steps[14] == 5);       // t = 0.5 s
  CHECK(steps.back() == 500);  // t = 50 s, the last state
  CHECK(std::is_sorted(steps.begin(), steps.end()));
  CHECK(FrameSteps(0.0, 1.0, 0.25, 4.0) == std::vector<int>{1, 2, 3, 4});
  CHECK(FrameSteps(2.0, 3.0, 0.5, 2.5).size() == 2);
  CHECK(StepAtFraction(0.0, 50.0, 0.1, 0.25) == 125);
  CHECK(StepAtFraction(0.0, 50.0, 0.1, 1.0) == 500);
}

TEST_CASE("anti-aliasing geometry: near-duplicates and dashes", "[render][tessellate]") {
  const std::vector<Point> parked = {{1, 1}, {1, 1}, {1.05f, 1}, {1, 1.1f}, {5, 1}, {5, 1}};
  const std::vector<Point> kept = DropNearDuplicates(parked, 0.3f);
  REQUIRE(kept.size() == 2);
  CHECK(kept.back().x == 5);

  const std::vector<std::vector<Point>> dashes = SplitDashes({{0, 0}, {100, 0}}, 6, 4);
  CHECK(dashes.size() == 10);
  for (const std::vector<Point>& d : dashes) {
    CHECK(d.back().x - d.front().x == Approx(6).margin(1e-4));
  }

  Mesh mesh;
  mesh.AddDisk(Disk{{10, 10}, 5, Hex(0xffffff)});
  REQUIRE_FALSE(mesh.Empty());
  // The fringe's outer ring is fully transparent and half a pixel beyond the radius.
  float max_r = 0;
  for (const Vertex& v : mesh.vertices) {
    const float r = std::hypot(v.x - 10, v.y - 10);
    if (r > max_r) max_r = r;
    if (r > 5.2f) CHECK(v.rgba[3] == 0);
  }
  CHECK(max_r == Approx(5.5f));
}

TEST_CASE("control history of one sensor", "[render][figure]") {
  const sim::MissionRecord record = testing::SmallRecord();
  const ControlHistory h = ControlHistoryOf(record, 1);
  CHECK(h.u.size() == 4);
  CHECK(h.times.size() == 5);
  CHECK(h.u[0].isApprox(Eigen::Vector2d(0.5, -0.25)));
  CHECK_THROWS_AS(ControlHistoryOf(record, 2), std::out_of_range);
  const std::vector<Mapping> m = ControlsFigureMappings(h, 1200, 700);
  REQUIRE(m.size() == 2);
  CHECK(m[0].pixels().y1 < m[1].pixels().y0);  // u_x above u_y
}
