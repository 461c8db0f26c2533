// DensityGrid: moments and mass of a density stored on a box of the grid.
#include "trackcover/sim/belief.hpp"

#include <algorithm>
#include <limits>

namespace trackcover::sim {

double DensityGrid::At(int ix, int iy) const {
  if (ix < ix0 || iy < iy0 || ix >= ix0 + nx || iy >= iy0 + ny) return 0.0;
  return values[static_cast<std::size_t>(iy - iy0) * nx + (ix - ix0)];
}

double DensityGrid::Mass() const {
  double s = 0.0;
  for (double v : values) s += v;
  return s * grid.CellArea();
}

Eigen::Vector2d DensityGrid::Mean() const {
  double m = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  for (int iy = iy0; iy < iy0 + ny; ++iy) {
    for (int ix = ix0; ix < ix0 + nx; ++ix) {
      const double v = At(ix, iy);
      m += v;
      first += v * grid.Node(ix, iy);
    }
  }
  return m != 0.0 ? Eigen::Vector2d(first / m) : Eigen::Vector2d::Zero();
}

Eigen::Matrix2d DensityGrid::Covariance() const {
  const Eigen::Vector2d mean = Mean();
  double m = 0.0;
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int iy = iy0; iy < iy0 + ny; ++iy) {
    for (int ix = ix0; ix < ix0 + nx; ++ix) {
      const double v = At(ix, iy);
      const Eigen::Vector2d d = grid.Node(ix, iy) - mean;
      m += v;
      second += v * d * d.transpose();
    }
  }
  return m != 0.0 ? Eigen::Matrix2d(second / m) : Eigen::Matrix2d::Zero();
}

double DensityGrid::MinValue() const {
  if (values.empty()) return 0.0;
  return *std::min_element(values.begin(), values.end());
}

}  // namespace trackcover::sim
