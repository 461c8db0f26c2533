#include "trackcover/render/density_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trackcover::render {

float DensityGrid::Max() const {
  if (values.empty()) return 0.0f;
  return *std::max_element(values.begin(), values.end());
}

DensityGrid GaussianDensity(double x0, double y0, double cell, int nx, int ny,
                            const Eigen::Vector2d& mean, double sigma) {
  DensityGrid grid{x0, y0, cell, nx, ny, {}};
  grid.values.resize(static_cast<std::size_t>(nx) * ny);
  const double norm = 1.0 / (2.0 * std::numbers::pi * sigma * sigma);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d d = grid.CellCenter(i, j) - mean;
      grid.values[static_cast<std::size_t>(j) * nx + i] =
          static_cast<float>(norm * std::exp(-0.5 * d.squaredNorm() / (sigma * sigma)));
    }
  }
  return grid;
}

}  // namespace trackcover::render
