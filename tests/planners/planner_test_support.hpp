#pragma once
// Shared by the planner tests: the paper scenarios, planner parameters and registry look-ups.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "support/paper_fig5.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"

namespace trackcover::planners::testing {

// A shipped scenario file (scenarios/), paper_fig5 unless told (support/paper_fig5.hpp).
inline sim::Scenario ShippedScenario(
    const std::string& file = trackcover::testing::kPaperFig5File) {
  return trackcover::testing::LoadShippedScenario(file);
}

inline sim::PlannerParam Param(std::string key, std::string value) {
  return {std::move(key), std::move(value), {"test", 0, 0}};
}

// A 200 m square, dt = 0.1 s, no sensors yet, and one target that barely moves: x1 ~ N(mean,
// variance I), any heading, speed uniform in [0, max_speed] over (0, tf].
inline sim::Scenario StillTargetScenario(const Eigen::Vector2d& mean, double variance,
                                         double max_speed, double tf) {
  sim::Scenario s;
  s.region = {0.0, 200.0, 0.0, 200.0};
  s.t0 = 0.0;
  s.tf = tf;
  s.time_step = 0.1;
  s.targets[0].model.initial_mean = mean;
  s.targets[0].model.initial_covariance = variance * Eigen::Matrix2d::Identity();
  sim::ManeuverInterval still;
  still.start = 0.0;
  still.end = tf;
  still.heading = sim::ScalarDistribution::Uniform(-std::numbers::pi, std::numbers::pi);
  still.speed = sim::ScalarDistribution::Uniform(0.0, max_speed);
  s.targets[0].model.intervals = {still};
  return s;
}

// A target that stays put: x1 ~ N((100, 100), 4 I), speed at most 5 cm/s, over 20 s; one 5 m
// sensor on a 5 m/s single integrator at each start. P_d(s) peaks at the mean, so the optimum
// is to fly there as fast as the bounds allow and stay.
inline sim::Scenario StaticTargetScenario(const std::vector<Eigen::Vector2d>& starts) {
  sim::Scenario s = StillTargetScenario({100.0, 100.0}, 4.0, 0.05, 20.0);
  s.name = "static_target";
  s.seed = 1;
  for (const Eigen::Vector2d& p : starts) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.hull_radius = 0.5;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(5.0);
    sensor.initial_position = p;
    s.sensors.push_back(sensor);
  }
  return s;
}

// `planner` with `params` set up and flown (FlyPlan) on `scenario`, its own precomputation.
inline FlownPlan FlyPlanner(const sim::Scenario& scenario, const std::string& planner,
                            std::vector<sim::PlannerParam> params = {}) {
  sim::Scenario with_planner = scenario;
  with_planner.planner.name = planner;
  with_planner.planner.params = std::move(params);
  const PlanningContext context(with_planner);
  auto p = BuiltinPlanners().Create(context);
  return FlyPlan(context, *p, with_planner);
}

// A plan of `steps` rows of n controls, each component uniform in [-bound, bound], drawn row by
// row, x before y.
inline std::vector<std::vector<Eigen::Vector2d>> RandomPlan(int steps, int n, double bound,
                                                            std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(-bound, bound);
  std::vector<std::vector<Eigen::Vector2d>> u(steps, std::vector<Eigen::Vector2d>(n));
  for (auto& row : u) {
    for (Eigen::Vector2d& v : row) v = {uniform(rng), uniform(rng)};
  }
  return u;
}

// Appends a sensor of FoV radius `radius`, a single integrator of top speed `speed`, at each of
// `positions`.
inline void AddSensors(sim::Scenario& scenario, const std::vector<Eigen::Vector2d>& positions,
                       double radius, double speed) {
  for (const Eigen::Vector2d& p : positions) {
    sim::SensorSpec sensor;
    sensor.fov_radius = radius;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(speed);
    sensor.initial_position = p;
    scenario.sensors.push_back(sensor);
  }
}

// A registered planner with its parameters validated as a scenario's would be.
inline std::unique_ptr<sim::Planner> MakePlanner(
    const PlanningContext& context, const std::string& name,
    const std::vector<sim::PlannerParam>& params = {}) {
  const PlannerRegistry registry = BuiltinPlanners();
  const PlannerEntry* entry = registry.Find(name);
  REQUIRE(entry != nullptr);
  return entry->make(context, ValidateParams(name, entry->params, params));
}

}  // namespace trackcover::planners::testing
