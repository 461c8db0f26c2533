#include "trackcover/planners/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "trackcover/sim/world.hpp"

namespace trackcover::planners {

namespace {

// Calls f(i, l, violation) for every pair of `positions` closer than r_i + r_l, by a sweep over
// x; violation = (r_i + r_l)^2 - ||s_i - s_l||^2 > 0.
template <typename F>
void ForOverlappingPairs(const std::vector<Eigen::Vector2d>& positions,
                         const std::vector<double>& radii, F&& f) {
  const int n = static_cast<int>(positions.size());
  if (n < 2) return;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return positions[a].x() < positions[b].x() || (positions[a].x() == positions[b].x() && a < b);
  });
  for (int a = 0; a < n; ++a) {
    const int i = order[a];
    for (int b = a + 1; b < n; ++b) {
      const int l = order[b];
      if (positions[l].x() - positions[i].x() > 2.0 * r_max) break;
      const double reach = radii[i] + radii[l];
      const double violation = reach * reach - (positions[i] - positions[l]).squaredNorm();
      if (violation > 0.0) f(std::min(i, l), std::max(i, l), violation);
    }
  }
}

}  // namespace

double MaxSeparationViolation(const std::vector<Eigen::Vector2d>& positions,
                              const std::vector<double>& radii) {
  double worst = 0.0;
  ForOverlappingPairs(positions, radii,
                      [&](int, int, double violation) { worst = std::max(worst, violation); });
  return worst;
}

SeparationOnceApart SeparationViolationOnceApart(
    const std::vector<std::vector<Eigen::Vector2d>>& positions, const std::vector<double>& radii) {
  SeparationOnceApart result;
  if (positions.empty()) return result;
  // The pairs overlapping at the start that have not parted yet, sorted.
  std::vector<std::pair<int, int>> unparted;
  ForOverlappingPairs(positions.front(), radii,
                      [&](int i, int l, double) { unparted.emplace_back(i, l); });
  std::sort(unparted.begin(), unparted.end());
  for (std::size_t k = 1; k < positions.size(); ++k) {
    const std::vector<Eigen::Vector2d>& row = positions[k];
    std::erase_if(unparted, [&](const std::pair<int, int>& pair) {
      const double reach = radii[pair.first] + radii[pair.second];
      return (row[pair.first] - row[pair.second]).squaredNorm() >= reach * reach;
    });
    ForOverlappingPairs(row, radii, [&](int i, int l, double violation) {
      if (std::binary_search(unparted.begin(), unparted.end(), std::pair(i, l))) return;
      result.violation = std::max(result.violation, violation);
    });
  }
  result.pairs_never_apart = static_cast<int>(unparted.size());
  return result;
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
  const SeparationOnceApart once_apart = SeparationViolationOnceApart(flown.positions, radii);
  flown.separation_violation_once_apart = once_apart.violation;
  flown.pairs_never_apart = once_apart.pairs_never_apart;
  return flown;
}

}  // namespace trackcover::planners
