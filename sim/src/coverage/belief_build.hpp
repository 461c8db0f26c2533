#pragma once
// The belief recursion of paper ref. [6]: f_X1 is the Gaussian, f_X(j+1) is f_Xj pushed
// through interval j's displacement V_j dt_j [cos T_j, sin T_j].
#include <vector>

#include "coverage/box.hpp"
#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim::coverage_detail {

struct BeliefChain {
  std::vector<Box<double>> values;  // f_Xj at the nodes, j = 0 .. m-1
  std::vector<Box<double>> coef;    // cubic-spline coefficients of each
  std::vector<BeliefMass> mass;
};

// Throws std::invalid_argument for a model the recursion cannot represent.
void CheckTargetModel(const TargetModel& target);

BeliefChain BuildBeliefChain(const TargetModel& target, const GridGeometry& grid);

// Spline coefficients with borders trimmed while their absolute sum stays under
// rel_budget of the total, so convolutions skip them; `pad` as in CubicPrefilter.
Box<double> TrimmedPrefilter(const Box<double>& values, int pad = 20, double rel_budget = 1e-14);

inline Rect GridRect(const GridGeometry& g) {
  return Rect{0, 0, g.nx, g.ny};
}

// Beyond this Mahalanobis radius the Gaussian f_X1 is below 1e-16 of its peak: the belief
// starts inside mu +- kGaussianReach sigma.
inline constexpr double kGaussianReach = 8.6;

// Mass below which a border row or column of a density box is dropped, per unit total.
inline constexpr double kBeliefTrimMass = 1e-12;
// Values (and spline coefficients) below this fraction of the box's largest are set to zero.
inline constexpr double kNegligibleRelative = 1e-16;

}  // namespace trackcover::sim::coverage_detail
