#pragma once
// Densities on the coverage grid: the position belief f_Xj at each maneuvering time (paper
// ref. [6]) and time-marginal densities of X(t), with the grid geometry to place them.
#include <Eigen/Core>
#include <vector>

namespace trackcover::sim {

// A node-centred square grid covering the region plus a margin: node (ix, iy) sits at
// (x0 + ix cell, y0 + iy cell) and stands for the cell x cell square around it.
struct GridGeometry {
  double x0 = 0.0;
  double y0 = 0.0;
  double cell = 1.0;  // m
  int nx = 0;
  int ny = 0;
  Eigen::Vector2d Node(int ix, int iy) const { return {x0 + ix * cell, y0 + iy * cell}; }
  double CellArea() const { return cell * cell; }
};

// A density (1/m^2) known at the nodes of the box [ix0, ix0 + nx) x [iy0, iy0 + ny) of `grid`
// and zero elsewhere: only the box holding non-negligible mass is stored.
struct DensityGrid {
  GridGeometry grid;
  int ix0 = 0;
  int iy0 = 0;
  int nx = 0;
  int ny = 0;
  std::vector<double> values;  // row-major: values[(iy - iy0) * nx + (ix - ix0)]

  double At(int ix, int iy) const;
  double Mass() const;  // sum of values times the cell area
  Eigen::Vector2d Mean() const;
  Eigen::Matrix2d Covariance() const;
  double MinValue() const;  // interpolation can leave tiny negative lobes; this says how big
};

// Mass bookkeeping for f_Xj: what the grid holds and what left it (the grid is finite, so
// mass pushed outside region + margin is dropped, and reported here).
struct BeliefMass {
  double time = 0.0;          // t_j
  double mass_on_grid = 0.0;  // integral of f_Xj over the grid
  double mass_lost = 0.0;     // 1 - mass_on_grid: left the grid at some t_i <= t_j
};

}  // namespace trackcover::sim
