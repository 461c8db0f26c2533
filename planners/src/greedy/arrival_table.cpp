#include "greedy/arrival_table.hpp"

#include <algorithm>
#include <cmath>

#include "sites/site_tracking.hpp"

namespace trackcover::planners {

ArrivalTable::ArrivalTable(const sim::DiscreteDynamics& dynamics, double control_weight,
                           const Eigen::Vector2d& extent, double spacing, double tolerance,
                           int max_steps)
    : spacing_(spacing) {
  half_x_ = static_cast<int>(std::ceil(extent.x() / spacing - 1e-9));
  half_y_ = static_cast<int>(std::ceil(extent.y() / spacing - 1e-9));
  nx_ = 2 * half_x_ + 1;
  ny_ = 2 * half_y_ + 1;
  steps_.assign(static_cast<std::size_t>(nx_) * ny_, max_steps + 1.0);
  SiteTracker tracker(dynamics, control_weight);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(dynamics.ad.rows());
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d site((ix - half_x_) * spacing, (iy - half_y_) * spacing);
      tracker.SetSite(site);
      Eigen::VectorXd s = rest;
      for (int k = 0; k <= max_steps; ++k) {
        if ((s.head<2>() - site).norm() <= tolerance) {
          steps_[static_cast<std::size_t>(iy) * nx_ + ix] = k;
          break;
        }
        s = dynamics.ad * s + dynamics.bd * tracker.Control(s);
      }
    }
  }
}

double ArrivalTable::Steps(const Eigen::Vector2d& displacement) const {
  const double fx = std::clamp(displacement.x() / spacing_ + half_x_, 0.0, nx_ - 1.0);
  const double fy = std::clamp(displacement.y() / spacing_ + half_y_, 0.0, ny_ - 1.0);
  // The cell's lower corner; a one-node axis (zero extent) has weight 0 on its upper side.
  const int ix = std::min(static_cast<int>(fx), std::max(nx_ - 2, 0));
  const int iy = std::min(static_cast<int>(fy), std::max(ny_ - 2, 0));
  const double wx = fx - ix;
  const double wy = fy - iy;
  auto at = [&](int x, int y) {
    return steps_[static_cast<std::size_t>(std::min(y, ny_ - 1)) * nx_ + std::min(x, nx_ - 1)];
  };
  return (1.0 - wy) * ((1.0 - wx) * at(ix, iy) + wx * at(ix + 1, iy)) +
         wy * ((1.0 - wx) * at(ix, iy + 1) + wx * at(ix + 1, iy + 1));
}

}  // namespace trackcover::planners
