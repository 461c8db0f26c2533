#pragma once
// The belief recursion of paper ref. [6]: f_X1 is the Gaussian, f_X(j+1) is f_Xj pushed
// through interval j's displacement V_j dt_j [cos T_j, sin T_j].
#include <vector>

#include "coverage_box.hpp"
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

// Spline coefficients with negligible borders trimmed, so convolutions skip them.
Box<double> TrimmedPrefilter(const Box<double>& values);

// Mass below which a border row or column of a density box is dropped, per unit total.
inline constexpr double kBeliefTrimMass = 1e-12;

}  // namespace trackcover::sim::coverage_detail
