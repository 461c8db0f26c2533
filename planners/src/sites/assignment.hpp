#pragma once
// Minimum-cost perfect assignment (Hungarian / Kuhn-Munkres, O(n^3)).
#include <Eigen/Core>
#include <vector>

namespace trackcover::planners {

// cost(i, j): cost of giving row i column j (square). Returns column per row. Ties resolve to
// the lowest indices, so the result is deterministic.
std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost);

// Sites to vehicles by minimum total Euclidean travel: site index per vehicle.
std::vector<int> AssignSites(const std::vector<Eigen::Vector2d>& starts,
                             const std::vector<Eigen::Vector2d>& sites);

}  // namespace trackcover::planners
