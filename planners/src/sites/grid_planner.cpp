#include "sites/grid_planner.hpp"

#include <cmath>

#include "sites/site_planner.hpp"

namespace trackcover::planners {

std::vector<Eigen::Vector2d> GridSites(const sim::Region& region, int n) {
  const double aspect = region.Width() / region.Height();
  const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(n * aspect) - 1e-9)));
  const int rows = (n + cols - 1) / cols;
  const double dx = region.Width() / cols;
  const double dy = region.Height() / rows;
  std::vector<Eigen::Vector2d> sites;
  sites.reserve(n);
  for (int row = 0; row < rows; ++row) {
    const int in_row = std::min(cols, n - row * cols);
    const double x_start = region.x_min + 0.5 * (region.Width() - in_row * dx);
    for (int c = 0; c < in_row; ++c) {
      sites.emplace_back(x_start + (c + 0.5) * dx, region.y_min + (row + 0.5) * dy);
    }
  }
  return sites;
}

PlannerEntry GridPlannerEntry() {
  PlannerEntry entry;
  entry.name = "grid";
  entry.summary = "fixed sites on a uniform grid over the region, reached under the dynamics";
  entry.params = {ControlWeightParam()};
  entry.make = [](const PlanningContext&, const ParamValues& values) {
    return std::make_unique<SitePlanner>(
        "grid",
        [](const sim::Scenario& scenario, const std::vector<Eigen::Vector2d>&) {
          return GridSites(scenario.region, scenario.NumSensors());
        },
        values.Double("control_weight"));
  };
  return entry;
}

}  // namespace trackcover::planners
