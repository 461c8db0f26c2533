#pragma once
// How the optimal-control planners rank the plans they could fly (the optimiser's, its start,
// the plans of two starts): separation first, then J. A plan within kSeparatedViolation counts
// as separated; of two that are not, the smaller violation wins whatever the J, so no flown plan
// violates separation more than a candidate it was preferred to. Overlapping FoVs count shared
// probability twice, so a J bought by overlap is no J.
#include "optimal_control/control_problem.hpp"

namespace trackcover::planners {

struct PlanMerit {
  double violation = 0.0;  // max c_il imposed over the plan, m^2 (ControlProblem::MaxViolation)
  double j = 0.0;          // J at the world's steps
};

inline bool Separated(const PlanMerit& m) {
  return m.violation <= kSeparatedViolation;
}

// Whether `a` ranks strictly above `b`.
inline bool RanksAbove(const PlanMerit& a, const PlanMerit& b) {
  if (Separated(a) && Separated(b)) return a.j > b.j;
  if (Separated(a) != Separated(b)) return Separated(a);
  if (a.violation != b.violation) return a.violation < b.violation;
  return a.j > b.j;
}

}  // namespace trackcover::planners
