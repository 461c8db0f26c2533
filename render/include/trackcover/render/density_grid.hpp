#pragma once
// The heat map's input: values of a density on a regular grid. Render's own plain struct, so
// it does not depend on how the pdf was computed (tools/ adapts the coverage library's grid).
#include <Eigen/Core>
#include <vector>

namespace trackcover::render {

struct DensityGrid {
  double x0 = 0.0;  // world position of the grid's lower-left corner (m)
  double y0 = 0.0;
  double cell = 1.0;  // square cells (m)
  int nx = 0;
  int ny = 0;
  // Row-major from y0 upwards: values[j * nx + i] is cell (i, j), centred at
  // (x0 + (i + 0.5) cell, y0 + (j + 0.5) cell). Units are whatever the source uses (1/m^2).
  std::vector<float> values;

  bool Empty() const { return nx <= 0 || ny <= 0 || values.empty(); }
  float Max() const;
  Eigen::Vector2d CellCenter(int i, int j) const {
    return {x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell};
  }
};

// A synthetic isotropic Gaussian (for tests, benchmarks and the docs): its mode is `mean`.
DensityGrid GaussianDensity(double x0, double y0, double cell, int nx, int ny,
                            const Eigen::Vector2d& mean, double sigma);

}  // namespace trackcover::render
