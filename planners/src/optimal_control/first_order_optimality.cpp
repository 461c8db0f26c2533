#include "optimal_control/first_order_optimality.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace trackcover::planners {

double ProjectedGradientNorm(const ControlPlan& u, const ControlPlan& g) {
  double largest = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t i = 0; i < u[k].size(); ++i) {
      const Eigen::Vector2d step = (u[k][i] + g[k][i]).cwiseMax(-1.0).cwiseMin(1.0) - u[k][i];
      largest = std::max(largest, step.cwiseAbs().maxCoeff());
    }
  }
  return largest;
}

FirstOrderOptimality MeasureFirstOrderOptimality(const ControlProblem& problem,
                                                 const ControlPlan& u,
                                                 const SeparationMultipliers& multipliers) {
  ControlPlan boxed = u;
  for (auto& row : boxed) {
    for (Eigen::Vector2d& v : row) v = v.cwiseMax(-1.0).cwiseMin(1.0);
  }
  ControlPlan grad;
  problem.Evaluate(boxed, multipliers, &grad);
  FirstOrderOptimality measured;
  measured.measured = true;
  measured.stationarity_absolute = ProjectedGradientNorm(boxed, grad);
  measured.stationarity = problem.NumSteps() * measured.stationarity_absolute;
  // Evaluate's max_violation only sees pairs near touching when penalised; MaxViolation sees all.
  measured.separation_violation = problem.MaxViolation(boxed);
  return measured;
}

namespace {

// One pair-step's column: what a unit multiplier adds to the gradient, as (index, value) of the
// flattened controls, 2 (k n + i) + c.
using OptimalityColumn = std::vector<std::pair<int, double>>;

std::vector<double> FlattenOptimalityGradient(const ControlPlan& g) {
  std::vector<double> flat;
  for (const auto& row : g) {
    for (const Eigen::Vector2d& v : row) {
      flat.push_back(v.x());
      flat.push_back(v.y());
    }
  }
  return flat;
}

// min || A x - b || over x >= 0 by Lawson and Hanson's active-set method: the pair-steps of a
// held plan far outnumber its controls, so the multipliers are not unique and a first-order
// method on them crawls; the active set ends on a basic solution.
Eigen::VectorXd OptimalityNonNegativeFit(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index cols = a.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(cols);
  std::vector<bool> passive(static_cast<std::size_t>(cols), false);
  const double tolerance = 1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff() * b.cwiseAbs().sum());
  for (int outer = 0; outer < 3 * cols + 10; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (!passive[j] && w[j] > tolerance && (best < 0 || w[j] > w[best])) best = j;
    }
    if (best < 0) break;
    passive[best] = true;
    for (int inner = 0; inner < 3 * cols + 10; ++inner) {
      std::vector<Eigen::Index> set;
      for (Eigen::Index j = 0; j < cols; ++j) {
        if (passive[j]) set.push_back(j);
      }
      Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(set.size()));
      for (std::size_t c = 0; c < set.size(); ++c) sub.col(c) = a.col(set[c]);
      const Eigen::VectorXd z_set = sub.colPivHouseholderQr().solve(b);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(cols);
      for (std::size_t c = 0; c < set.size(); ++c) z[set[c]] = z_set[c];
      double step = 1.0;
      bool feasible = true;
      for (const Eigen::Index j : set) {
        if (z[j] <= 0.0) {
          feasible = false;
          step = std::min(step, x[j] / (x[j] - z[j]));
        }
      }
      if (feasible) {
        x = z;
        break;
      }
      x += step * (z - x);
      for (const Eigen::Index j : set) {
        if (x[j] <= 1e-15) {
          x[j] = 0.0;
          passive[j] = false;
        }
      }
    }
  }
  return x;
}

// The same fit by coordinate descent on the sparse columns, for more pair-steps than the
// active-set method's dense solves afford: a fit short of the best only overstates the
// stationarity measured with it, so the test stays conservative.
std::vector<double> OptimalityCoordinateFit(const std::vector<OptimalityColumn>& columns,
                                            const std::vector<int>& row_of, std::vector<double> r,
                                            int sweeps) {
  std::vector<double> gamma(columns.size(), 0.0);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    double largest_move = 0.0;
    for (std::size_t a = 0; a < columns.size(); ++a) {
      double slope = 0.0, curvature = 0.0;
      for (const auto& [e, c] : columns[a]) {
        if (row_of[e] < 0) continue;
        slope += r[e] * c;
        curvature += c * c;
      }
      if (curvature <= 0.0) continue;
      const double next = std::max(0.0, gamma[a] - slope / curvature);
      const double move = next - gamma[a];
      if (move == 0.0) continue;
      for (const auto& [e, c] : columns[a]) r[e] += move * c;
      gamma[a] = next;
      largest_move = std::max(largest_move, std::abs(move));
    }
    if (largest_move == 0.0) break;
  }
  return gamma;
}

}  // namespace

SeparationMultipliers EstimateSeparationMultipliers(const ControlProblem& problem,
                                                    const ControlPlan& u, double slack) {
  constexpr double kTinyRho = 1e-9;
  SeparationMultipliers none;
  none.rho = kTinyRho;
  const int n = problem.NumVehicles();
  const sim::NetworkPositions fine = problem.FineRollout(u);
  std::vector<std::uint64_t> keys;
  for (std::size_t m = 0; m < fine.size(); ++m) {
    for (int i = 0; i < n; ++i) {
      for (int l = i + 1; l < n; ++l) {
        const double reach = problem.Required(static_cast<int>(m), i, l) + slack;
        if ((fine[m][i] - fine[m][l]).squaredNorm() < reach * reach) {
          keys.push_back(ControlProblem::Key(static_cast<int>(m), i, l));
        }
      }
    }
  }
  if (keys.empty()) return none;
  // One evaluation per column: beyond this many the fit keeps the first (earliest) ones (a
  // poorer fit only overstates the stationarity).
  constexpr std::size_t kMaxFitColumns = 2000;
  if (keys.size() > kMaxFitColumns) keys.resize(kMaxFitColumns);
  ControlPlan grad;
  problem.Evaluate(u, none, &grad);
  const std::vector<double> base = FlattenOptimalityGradient(grad);
  std::vector<OptimalityColumn> columns;
  for (const std::uint64_t key : keys) {
    SeparationMultipliers unit = none;
    unit.gamma = {{key, 1.0}};
    problem.Evaluate(u, unit, &grad);
    const std::vector<double> with = FlattenOptimalityGradient(grad);
    OptimalityColumn column;
    for (std::size_t e = 0; e < with.size(); ++e) {
      if (with[e] != base[e]) column.emplace_back(static_cast<int>(e), with[e] - base[e]);
    }
    columns.push_back(std::move(column));
  }
  // Rows: the controls off the bounds (a control on one is stationary whenever its gradient
  // pushes outward; the measure itself judges those).
  const std::vector<double> flat_u = FlattenOptimalityGradient(u);
  std::vector<int> row_of(flat_u.size(), -1);
  int rows = 0;
  for (std::size_t e = 0; e < flat_u.size(); ++e) {
    if (std::abs(flat_u[e]) < 1.0 - 1e-9) row_of[e] = rows++;
  }
  // Dense active-set solves while their QRs (rows x pairs^2 per pass) stay small: the sizes
  // direct is for.
  const double dense_work = static_cast<double>(rows) * static_cast<double>(columns.size()) *
                            static_cast<double>(columns.size());
  std::vector<double> gamma;
  if (dense_work > 1e8 || rows == 0) {
    gamma = OptimalityCoordinateFit(columns, row_of, base, 1000);
  } else {
    Eigen::MatrixXd fit = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(columns.size()));
    Eigen::VectorXd b(rows);
    for (std::size_t e = 0; e < flat_u.size(); ++e) {
      if (row_of[e] >= 0) b[row_of[e]] = -base[e];
    }
    for (std::size_t c = 0; c < columns.size(); ++c) {
      for (const auto& [e, value] : columns[c]) {
        if (row_of[e] >= 0) fit(row_of[e], static_cast<Eigen::Index>(c)) = value;
      }
    }
    // Scaled to O(1) for the fit's tolerances: gradients here are ~1e-4.
    const double scale = std::max(fit.cwiseAbs().maxCoeff(), 1e-300);
    const Eigen::VectorXd fitted = OptimalityNonNegativeFit(fit / scale, b / scale);
    gamma.assign(fitted.data(), fitted.data() + fitted.size());
  }
  SeparationMultipliers estimated = none;
  for (std::size_t a = 0; a < keys.size(); ++a) {
    if (gamma[a] > 0.0) estimated.gamma.emplace_back(keys[a], gamma[a]);
  }
  std::sort(estimated.gamma.begin(), estimated.gamma.end());
  return estimated;
}

}  // namespace trackcover::planners
