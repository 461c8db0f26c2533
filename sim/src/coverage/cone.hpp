#pragma once
// The inner two integrals of eq. 14 for one segment origin x_j: with d = s - x_j,
//   G(d) = int_{heading cone} f_Theta(theta) [F_V(tan mu) - F_V(tan eta)] dtheta
//        = P(|tau V u(Theta) - d| <= r),
// the probability that a track leaving x_j is inside the sensor disk tau seconds later.
#include "coverage/pdf.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim::coverage_detail {

class ConeIntegral {
 public:
  // tau > 0: time since the interval's maneuvering time t_j; r: the sensor radius.
  ConeIntegral(const ManeuverInterval& interval, double tau, double r, int nodes_per_piece);

  double operator()(double dx, double dy) const;

  // G is 1 for |d| <= InnerRadius() and 0 for |d| >= OuterRadius().
  double InnerRadius() const { return r_ - tau_ * speed_.High(); }
  double OuterRadius() const { return r_ + tau_ * speed_.High(); }

 private:
  double PointHeading(double dx, double dy) const;
  // Integral over heading offsets phi in [phi1, phi2] (no kink inside) of one heading-cone
  // segment whose heading is theta0 + phi.
  double PieceOutside(double d, double phi1, double phi2, double theta0) const;
  double PieceInside(double d, double phi1, double phi2, double theta0) const;
  // Gauss nodes for a piece of heading width `width` over which the speed bounds sweep
  // `speed_span`: more where a narrow truncated normal varies across it.
  int NodesFor(double width, double speed_span) const;
  double SpeedMass(double v_lo, double v_hi) const {
    return speed_.Cdf(v_hi) - (v_lo > 0.0 ? speed_.Cdf(v_lo) : 0.0);
  }

  FastPdf heading_;
  FastPdf speed_;
  double tau_;
  double r_;
  int nodes_;
  double theta_lo_;
  double theta_width_;
};

}  // namespace trackcover::sim::coverage_detail
