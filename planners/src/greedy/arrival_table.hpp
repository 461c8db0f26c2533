#pragma once
// How long a vehicle takes to reach a site under the drive-to-site feedback (SiteTracker):
// tabulated over the displacement from a start at rest, by closed-loop rollouts on a grid,
// interpolated bilinearly. Exact at the nodes whenever the position does not feed back into the
// dynamics (integrators: A's position columns are zero), since the closed loop is then the
// same wherever the site is; an approximation for other LTI vehicles.
#include <Eigen/Core>
#include <vector>

#include "trackcover/sim/vehicle.hpp"

namespace trackcover::planners {

class ArrivalTable {
 public:
  // Displacements |dx| <= extent.x(), |dy| <= extent.y() on a `spacing` grid; arrival is the
  // first step within `tolerance` of the site; rollouts stop after `max_steps` (never reached).
  ArrivalTable(const sim::DiscreteDynamics& dynamics, double control_weight,
               const Eigen::Vector2d& extent, double spacing, double tolerance, int max_steps);

  // Steps from rest to arrival for a site at `displacement` from the start (fractional, by
  // interpolation; > max_steps when out of reach within the rollout).
  double Steps(const Eigen::Vector2d& displacement) const;

 private:
  double spacing_ = 1.0;
  int nx_ = 0;  // nodes along x: dx = (ix - half_x_) spacing
  int ny_ = 0;
  int half_x_ = 0;
  int half_y_ = 0;
  std::vector<double> steps_;  // row-major [iy * nx_ + ix]
};

}  // namespace trackcover::planners
