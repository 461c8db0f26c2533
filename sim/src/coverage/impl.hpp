#pragma once
// What CoverageModel and FastCoverage share: the immutable beliefs and their splines.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "coverage/box.hpp"
#include "trackcover/sim/coverage.hpp"

namespace trackcover::sim {

struct CoverageModel::Impl {
  TargetModel target;
  Region region;
  CoverageSettings settings;
  GridGeometry grid;
  std::vector<DensityGrid> beliefs;                      // f_Xj values, one per interval
  std::vector<coverage_detail::Box<double>> coef;        // their cubic-spline coefficients
  int coarsening = 1;                                    // fast path grid = coarsening x cell
  std::vector<coverage_detail::Box<float>> coarse_coef;  // beliefs' splines on that grid
  std::vector<BeliefMass> mass;
  double exact_node_spacing = 1.0;  // resolved from settings
  double precompute_seconds = 0.0;
};

namespace coverage_detail {

// The smallest standard deviation of the target's start, sqrt of the covariance's smallest
// eigenvalue: it sets the belief grid's cell and the start's cell averaging.
inline double SigmaMin(const TargetModel& target) {
  return std::sqrt(
      std::max(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(target.initial_covariance)
                   .eigenvalues()
                   .minCoeff(),
               0.0));
}

// Which interval holds t ((t_j, t_{j+1}] semantics, T0 in the first) and tau = t - t_j;
// throws std::out_of_range outside [T0, Tf].
struct IntervalTime {
  int j = 0;
  double tau = 0.0;
};
IntervalTime LocateTime(const TargetModel& target, double t);

// Nodes per axis of the belief grid over the region plus the margin, as doubles so that a
// size check can run before they become ints.
Eigen::Vector2d BeliefGridNodes(const Region& region, const CoverageSettings& settings);

DensityGrid ToDensityGrid(const GridGeometry& grid, Box<double> box);
Box<double> ToBox(const DensityGrid& density);

}  // namespace coverage_detail
}  // namespace trackcover::sim
