#pragma once
// The likelihood of one sensor's Boolean report given the target's position x (docs/belief.md):
//   P(no report | x) = (1 - pf) (1 - pd 1[|x - s| <= r]) others_silent,  pf = 1 - exp(-lambda)
// (a Poisson number of false alarms with mean lambda: pf is the chance of at least one), and
// P(report | x) = 1 - P(no report | x).
#include <Eigen/Core>
#include <cmath>

#include "trackcover/sim/target_belief.hpp"

namespace trackcover::sim::belief_detail {

class LookLikelihood {
 public:
  LookLikelihood(const Look& look, double others_silent)
      : center_(look.position), r2_(look.radius * look.radius), detected_(look.detected) {
    const double no_false_alarm = std::exp(-look.false_alarm_rate);
    silent_outside_ = no_false_alarm * others_silent;
    silent_inside_ = silent_outside_ * (1.0 - look.detection_probability);
  }

  bool Inside(const Eigen::Vector2d& x) const { return (x - center_).squaredNorm() <= r2_; }
  double InsideValue() const { return detected_ ? 1.0 - silent_inside_ : silent_inside_; }
  double OutsideValue() const { return detected_ ? 1.0 - silent_outside_ : silent_outside_; }
  double At(const Eigen::Vector2d& x) const { return Inside(x) ? InsideValue() : OutsideValue(); }
  const Eigen::Vector2d& Center() const { return center_; }
  double Radius() const { return std::sqrt(r2_); }

 private:
  Eigen::Vector2d center_;
  double r2_;
  bool detected_;
  double silent_outside_ = 1.0;
  double silent_inside_ = 1.0;
};

}  // namespace trackcover::sim::belief_detail
