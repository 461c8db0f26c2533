#pragma once
// Keeps the FoVs of vehicles driving to their sites apart (||s_i - s_l|| >= r_i + r_l at every
// step), so a site planner's transits do not cross: each step the vehicles, one after another in
// a priority order, take the control nearest their tracker's among a few candidates whose next
// position keeps clear of every other vehicle. A vehicle checks its next position against the
// next positions of those already moved this step and the present positions of the rest, who
// check theirs against it in turn; so every pair is checked once against where both end the
// step. Holding position is always clear for a vehicle that can hold it (the single integrator),
// so from separated starts the FoVs stay apart; a pair that starts too close never closes in,
// and parts when it can.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "trackcover/sim/vehicle.hpp"

namespace trackcover::planners {

// From this many sensors on, greedy's transits keep their FoVs apart by default (transit=auto),
// the optimal-control planners fly a separated greedy when neither their plan nor its start
// keeps apart, and vim ends a round whose sensors stack past J = 1. Below it they fly as they
// did before (issue 21): at the paper's n = 20 greedy's straight drives do cross, and the
// Monte-Carlo job there is kept unchanged byte for byte.
inline constexpr int kKeepApartSensors = 100;

class SeparationKeeper {
 public:
  // Per vehicle: its dynamics over one step and FoV radius; `priority` lists every vehicle once,
  // the first moving first.
  SeparationKeeper(std::vector<sim::DiscreteDynamics> dynamics, std::vector<double> radii,
                   std::vector<int> priority);
  // Replaces the desired controls in place by the ones the vehicles take from `states`.
  void Filter(std::span<const Eigen::VectorXd> states, std::span<Eigen::Vector2d> controls) const;

 private:
  std::vector<sim::DiscreteDynamics> dynamics_;
  std::vector<Eigen::Matrix2d> hold_;  // pinv of B_d's position rows: the control that holds
  std::vector<double> radii_;
  std::vector<double> parting_;  // per step, how far a vehicle surely moves: its share of parting
  std::vector<double> input_reach_;  // the farthest a control |u| <= 1 moves it in a step
  std::vector<int> priority_;
  double max_radius_ = 0.0;
  std::vector<Eigen::Matrix2d> turns_;     // the turns of the desired control tried, in order
  std::vector<Eigen::Vector2d> headings_;  // full-speed controls all round
};

}  // namespace trackcover::planners
