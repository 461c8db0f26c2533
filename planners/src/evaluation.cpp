#include "trackcover/planners/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "trackcover/sim/world.hpp"

namespace trackcover::planners {

double MaxSeparationViolation(const std::vector<Eigen::Vector2d>& positions,
                              const std::vector<double>& radii) {
  const int n = static_cast<int>(positions.size());
  if (n < 2) return 0.0;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return positions[a].x() < positions[b].x() || (positions[a].x() == positions[b].x() && a < b);
  });
  double worst = 0.0;
  for (int a = 0; a < n; ++a) {
    const int i = order[a];
    for (int b = a + 1; b < n; ++b) {
      const int l = order[b];
      if (positions[l].x() - positions[i].x() > 2.0 * r_max) break;
      const double reach = radii[i] + radii[l];
      worst = std::max(worst, reach * reach - (positions[i] - positions[l]).squaredNorm());
    }
  }
  return worst;
}

FlownPlan FlyPlan(const PlanningContext& context, sim::Planner& planner,
                  const sim::Scenario& condition) {
  using Clock = std::chrono::steady_clock;
  const std::vector<Eigen::Vector2d> starts = sim::InitialPositions(condition, condition.seed);
  sim::WorldOptions options;
  options.beliefs = planner.UsesBelief();
  sim::World world(condition, starts, {}, options);
  FlownPlan flown;
  const auto plan_start = Clock::now();
  planner.Setup(condition, world.state().vehicle_states);
  const auto fly_start = Clock::now();
  flown.plan_seconds = std::chrono::duration<double>(fly_start - plan_start).count();
  flown.report = planner.Report();

  const int steps = condition.NumSteps();
  auto snapshot = [&] {
    flown.times.push_back(world.state().time);
    std::vector<Eigen::Vector2d> row;
    row.reserve(world.state().vehicle_states.size());
    for (const Eigen::VectorXd& s : world.state().vehicle_states) row.push_back(s.head<2>());
    flown.positions.push_back(std::move(row));
  };
  snapshot();
  while (!world.Done()) {
    flown.contact_events += static_cast<int>(world.Step(planner).contacts.size());
    flown.controls.push_back(world.state().last_controls);
    snapshot();
  }
  flown.fly_seconds = std::chrono::duration<double>(Clock::now() - fly_start).count();

  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : condition.sensors) radii.push_back(sensor.fov_radius);
  const sim::NetworkPositions flown_steps(flown.positions.begin() + 1, flown.positions.end());
  flown.objective =
      context.WorldStepCoverage().Objective(flown_steps, radii, nullptr, &flown.pd_sum);
  for (int k = 1; k <= steps; ++k) {
    flown.max_separation_violation =
        std::max(flown.max_separation_violation, MaxSeparationViolation(flown.positions[k], radii));
  }
  return flown;
}

}  // namespace trackcover::planners
