#include "coverage/belief_build.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "coverage/kernel.hpp"
#include "coverage/spline.hpp"

namespace trackcover::sim::coverage_detail {
namespace {

// Point values of N(mu, Sigma) at the nodes; where the smallest standard deviation is under
// 1.5 cells the point values would alias, so each node gets its cell's average instead.
Box<double> InitialGaussian(const TargetModel& target, const GridGeometry& grid) {
  const Eigen::Matrix2d& cov = target.initial_covariance;
  const Eigen::Matrix2d inv = cov.inverse();
  const double norm = 1.0 / (2.0 * std::numbers::pi * std::sqrt(cov.determinant()));
  const double sigma_min =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues().minCoeff());
  const int sub = std::max(1, static_cast<int>(std::ceil(1.5 * grid.cell / sigma_min)));
  const Eigen::Vector2d mu = target.initial_mean;
  const double hx = kGaussianReach * std::sqrt(cov(0, 0));
  const double hy = kGaussianReach * std::sqrt(cov(1, 1));
  // The Gaussian's reach, clipped to the grid before anything is allocated.
  auto index = [&](double x, double origin) {
    return std::clamp((x - origin) / grid.cell, -1.0, static_cast<double>(grid.nx + grid.ny));
  };
  const int x0 = std::max(static_cast<int>(std::floor(index(mu.x() - hx, grid.x0))), 0);
  const int y0 = std::max(static_cast<int>(std::floor(index(mu.y() - hy, grid.y0))), 0);
  const int x1 = std::min(static_cast<int>(std::ceil(index(mu.x() + hx, grid.x0))) + 1, grid.nx);
  const int y1 = std::min(static_cast<int>(std::ceil(index(mu.y() + hy, grid.y0))) + 1, grid.ny);
  Box<double> box = Box<double>::Zeros(x0, y0, x1 - x0, y1 - y0);
  for (int iy = y0; iy < y1; ++iy) {
    double* row = box.Row(iy);
    for (int ix = x0; ix < x1; ++ix) {
      const Eigen::Vector2d node = grid.Node(ix, iy);
      double s = 0.0;
      for (int a = 0; a < sub; ++a) {
        for (int b = 0; b < sub; ++b) {
          const Eigen::Vector2d p =
              node + grid.cell * Eigen::Vector2d((a + 0.5) / sub - 0.5, (b + 0.5) / sub - 0.5);
          const Eigen::Vector2d z = p - mu;
          s += std::exp(-0.5 * z.dot(inv * z));
        }
      }
      row[ix - x0] = norm * s / (sub * sub);
    }
  }
  FlushNegligible(&box, kNegligibleRelative * MaxAbs(box));
  CropAndTrim(&box, GridRect(grid), kBeliefTrimMass / grid.CellArea());
  return box;
}

}  // namespace

void CheckTargetModel(const TargetModel& target) {
  if (target.intervals.empty()) {
    throw std::invalid_argument("coverage: the target model has no maneuvering interval");
  }
  Eigen::LLT<Eigen::Matrix2d> llt(target.initial_covariance);
  if (llt.info() != Eigen::Success || !target.initial_covariance.allFinite()) {
    throw std::invalid_argument("coverage: the initial covariance is not positive definite");
  }
  for (std::size_t j = 0; j < target.intervals.size(); ++j) {
    const ManeuverInterval& in = target.intervals[j];
    const std::string where = "coverage: interval " + std::to_string(j) + ": ";
    if (!(in.end > in.start)) throw std::invalid_argument(where + "empty time interval");
    if (j > 0 && in.start != target.intervals[j - 1].end) {
      throw std::invalid_argument(where + "does not start where the previous one ends");
    }
    if (!(in.speed.low >= 0.0) || in.speed.high < in.speed.low) {
      throw std::invalid_argument(where + "speed support must lie in [0, inf)");
    }
    const double width = in.heading.high - in.heading.low;
    if (!(width >= 0.0) || width > 2.0 * std::numbers::pi + 1e-12) {
      throw std::invalid_argument(where + "heading support must be an arc of at most 2 pi");
    }
  }
}

Box<double> TrimmedPrefilter(const Box<double>& values, int pad, double rel_budget) {
  Box<double> coef = CubicPrefilter(values, pad);
  double abs_sum = 0.0;
  for (double c : coef.v) abs_sum += std::abs(c);
  CropAndTrim(&coef, Extent(coef), rel_budget * abs_sum);
  FlushNegligible(&coef, kNegligibleRelative * MaxAbs(coef));
  return coef;
}

BeliefChain BuildBeliefChain(const TargetModel& target, const GridGeometry& grid) {
  CheckTargetModel(target);
  BeliefChain chain;
  const int m = static_cast<int>(target.intervals.size());
  Box<double> values = InitialGaussian(target, grid);
  for (int j = 0; j < m; ++j) {
    const double on_grid = values.Sum() * grid.CellArea();
    chain.mass.push_back({target.intervals[j].start, on_grid, 1.0 - on_grid});
    chain.coef.push_back(TrimmedPrefilter(values));
    chain.values.push_back(values);
    if (j + 1 == m) break;
    const ManeuverInterval& in = target.intervals[j];
    const Box<double> kernel =
        DisplacementKernel(in.heading, in.speed, in.Duration(), grid.cell, 0.5 * grid.cell);
    values = Convolve(chain.coef.back(), kernel);
    FlushNegligible(&values, kNegligibleRelative * MaxAbs(values));
    CropAndTrim(&values, GridRect(grid), kBeliefTrimMass / grid.CellArea());
  }
  return chain;
}

}  // namespace trackcover::sim::coverage_detail
