#pragma once
// `grid` (paper ref. [25]): n fixed sites on a uniform grid over the region.
#include <Eigen/Core>
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// Cell centres of a cols x rows grid with cols/rows close to the region's aspect ratio and
// cols * rows >= n; a last, partial row is centred.
std::vector<Eigen::Vector2d> GridSites(const sim::Region& region, int n);

PlannerEntry GridPlannerEntry();

}  // namespace trackcover::planners
