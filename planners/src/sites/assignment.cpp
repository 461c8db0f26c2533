#include "sites/assignment.hpp"

#include <limits>
#include <stdexcept>

namespace trackcover::planners {

std::vector<int> MinCostAssignment(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  if (cost.cols() != n) throw std::invalid_argument("MinCostAssignment needs a square matrix");
  const double inf = std::numeric_limits<double>::infinity();
  // Potentials u (rows), v (columns); match[j] = row matched to column j; 1-based with a
  // virtual column 0, the classic shortest augmenting path formulation.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);
  for (int row = 1; row <= n; ++row) {
    match[0] = row;
    int col0 = 0;
    std::vector<double> min_slack(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[col0] = 1;
      const int r = match[col0];
      double delta = inf;
      int col1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double slack = cost(r - 1, j - 1) - u[r] - v[j];
        if (slack < min_slack[j]) {
          min_slack[j] = slack;
          way[j] = col0;
        }
        if (min_slack[j] < delta) {
          delta = min_slack[j];
          col1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[match[j]] += delta;
          v[j] -= delta;
        } else {
          min_slack[j] -= delta;
        }
      }
      col0 = col1;
    } while (match[col0] != 0);
    do {
      const int col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<int> column_of_row(n, -1);
  for (int j = 1; j <= n; ++j) column_of_row[match[j] - 1] = j - 1;
  return column_of_row;
}

std::vector<int> AssignSites(const std::vector<Eigen::Vector2d>& starts,
                             const std::vector<Eigen::Vector2d>& sites) {
  const int n = static_cast<int>(starts.size());
  Eigen::MatrixXd cost(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) cost(i, j) = (starts[i] - sites[j]).norm();
  }
  return MinCostAssignment(cost);
}

}  // namespace trackcover::planners
