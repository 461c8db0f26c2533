// World-step throughput against a bare Box2D world of the same bodies (velocities set, Step
// called, nothing else), n = 10 .. 10000. Run: build/bin/bench_world
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <numbers>

#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/world.hpp"

using namespace trackcover;

namespace {

constexpr double kDt = 0.1;
constexpr double kMaxSpeed = 1.5;  // m/s: 0.21 m per step, one Box2D step per world step

// n vehicles on a jittered lattice with 10 m spacing, so density is the same for every n.
// Each flies a circle of radius kMaxSpeed / kTurnRate (about 3 m) with its own phase: the
// vehicles keep moving without piling up against the walls, as in a mission.
struct Layout {
  sim::Scenario scenario;
  std::vector<Eigen::Vector2d> starts;
  std::vector<double> phases;
};

constexpr double kTurnRate = 0.5;  // rad/s

Eigen::Vector2d ControlAt(double phase, long step) {
  const double angle = phase + kTurnRate * kDt * static_cast<double>(step);
  return {std::cos(angle), std::sin(angle)};
}

Layout MakeLayout(int n) {
  Layout layout;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  sim::Scenario& s = layout.scenario;
  s.name = "bench";
  s.region = {0.0, side * 10.0, 0.0, side * 10.0};
  s.t0 = 0.0;
  s.tf = 1e5;
  s.time_step = kDt;
  sim::ManeuverInterval interval;
  interval.start = s.t0;
  interval.end = s.tf;
  interval.heading = sim::ScalarDistribution::Uniform(0.0, 1.0);
  interval.speed = sim::ScalarDistribution::Uniform(0.0, 0.001);
  s.targets[0].model.initial_mean = {5.0, 5.0};
  s.targets[0].model.intervals = {interval};
  std::mt19937_64 rng = sim::MakeStream(1, sim::kStreamSampling);
  for (int i = 0; i < n; ++i) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 3.0;
    sensor.hull_radius = 0.5;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(kMaxSpeed);
    s.sensors.push_back(sensor);
    layout.starts.emplace_back((i % side + 0.3 + 0.4 * sim::UniformOpen01(rng)) * 10.0,
                               (i / side + 0.3 + 0.4 * sim::UniformOpen01(rng)) * 10.0);
    layout.phases.push_back(2.0 * std::numbers::pi * sim::UniformOpen01(rng));
  }
  return layout;
}

class CirclingPlanner : public sim::Planner {
 public:
  explicit CirclingPlanner(std::vector<double> phases) : phases_(std::move(phases)) {}
  std::string Name() const override { return "circling"; }
  void Setup(const sim::Scenario&, std::span<const Eigen::VectorXd>) override {}
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    for (std::size_t i = 0; i < controls.size(); ++i) {
      controls[i] = ControlAt(phases_[i], observation.step);
    }
  }

 private:
  std::vector<double> phases_;
};

void BM_BareBox2D(benchmark::State& state) {
  const Layout layout = MakeLayout(static_cast<int>(state.range(0)));
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  const sim::Region& r = layout.scenario.region;
  const b2BodyDef wall_def;
  b2Body* wall = world.CreateBody(&wall_def);
  const b2Vec2 c[4] = {{float(r.x_min), float(r.y_min)},
                       {float(r.x_max), float(r.y_min)},
                       {float(r.x_max), float(r.y_max)},
                       {float(r.x_min), float(r.y_max)}};
  for (int e = 0; e < 4; ++e) {
    b2EdgeShape edge;
    edge.SetTwoSided(c[e], c[(e + 1) % 4]);
    wall->CreateFixture(&edge, 0.0f);
  }
  std::vector<b2Body*> bodies;
  for (const Eigen::Vector2d& p : layout.starts) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;
    def.position.Set(float(p.x()), float(p.y()));
    b2Body* body = world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = 0.5f;
    body->CreateFixture(&circle, 1.0f);
    bodies.push_back(body);
  }
  long step = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const Eigen::Vector2d u = ControlAt(layout.phases[i], step) * kMaxSpeed;
      bodies[i]->SetLinearVelocity(b2Vec2(float(u.x()), float(u.y())));
    }
    world.Step(float(kDt), 8, 3);
    ++step;
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_WorldStep(benchmark::State& state) {
  const Layout layout = MakeLayout(static_cast<int>(state.range(0)));
  sim::TargetTrack track;
  track.times = {0.0, 1e5};
  track.waypoints = {{5.0, 5.0}, {5.0, 5.0}};
  track.headings = {0.0};
  track.speeds = {0.0};
  sim::World world(layout.scenario, layout.starts, {track});
  CirclingPlanner planner(layout.phases);
  for (auto _ : state) world.Step(planner);
  state.counters["steps_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_WorldStepGridPlanner(benchmark::State& state) {
  Layout layout = MakeLayout(static_cast<int>(state.range(0)));
  for (std::size_t i = 0; i < layout.starts.size(); ++i) {
    layout.scenario.sensors[i].initial_position = layout.starts[i];
  }
  sim::World world(layout.scenario, layout.starts, {});
  const planners::PlanningContext context(layout.scenario);
  auto planner = planners::BuiltinPlanners().Create(context);
  planner->Setup(layout.scenario, world.state().vehicle_states);
  for (auto _ : state) world.Step(*planner);
  state.counters["steps_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_BareBox2D)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldStep)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldStepGridPlanner)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
