#pragma once
// `random` (paper ref. [25]): n fixed sites drawn uniformly in the region.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "trackcover/planners/planner_entry.hpp"

namespace trackcover::planners {

// Uniform sites from MakeStream(seed, kStreamPlanner); each new site keeps at least
// `min_distance` from earlier ones (rejection, bounded tries, then accepted anyway).
std::vector<Eigen::Vector2d> RandomSites(const sim::Region& region, int n, std::uint64_t seed,
                                         double min_distance);

PlannerEntry RandomPlannerEntry();

}  // namespace trackcover::planners
