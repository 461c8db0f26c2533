#pragma once
// First-order optimality of the bounded, separated problem (issue 19 item 3), measured the same
// way at the plan every optimal-control method ends with:
//  - stationarity: K || P_box(u + g) - u ||_inf, g the gradient of the augmented Lagrangian Phi
//    (the merit at the method's final multipliers) w.r.t. the controls, P_box the projection on
//    |u| <= 1 (MinimiseOnBox's own measure). Absolute per control, times K: Phi = (1/K) sum_k,
//    and u_k moves the state over one interval of T/K, so dPhi/du_k falls like 1/K^2 ... K g_k
//    is the same for any K of a horizon (dJ per unit control, each held 1/K of it), and the
//    same on a coarse level (a control held f intervals: f times the gradient, K / f steps).
//    Not relative to the start's gradient: a start far from the belief's mass has almost none
//    (1 sensor 3.5 sigma out: 100x below the optimum's scale), which made the test a measure of
//    the start.
//  - separation_violation: max c_il over the separation times, m^2 (Evaluate's max_violation).
// A plan is converged exactly when both are within their tolerances.
#include <limits>

#include "optimal_control/control_problem.hpp"

namespace trackcover::planners {

struct OptimalityTolerances {
  double stationarity = 1e-4;              // K || P_box(u + g) - u ||_inf
  double violation = kSeparatedViolation;  // m^2
};

struct FirstOrderOptimality {
  double stationarity = std::numeric_limits<double>::infinity();           // K times the next
  double stationarity_absolute = std::numeric_limits<double>::infinity();  // || P(u + g) - u ||
  double separation_violation = std::numeric_limits<double>::infinity();   // m^2
  bool measured = false;
  bool Met(const OptimalityTolerances& tolerances) const {
    return measured && stationarity <= tolerances.stationarity &&
           separation_violation <= tolerances.violation;
  }
};

// || P_box(u + g) - u ||_inf for a gradient g of the merit at u (u already within the box).
double ProjectedGradientNorm(const ControlPlan& u, const ControlPlan& g);

// Both residuals at `u` with `multipliers` (the method's final ones; none: Phi alone).
FirstOrderOptimality MeasureFirstOrderOptimality(const ControlProblem& problem,
                                                 const ControlPlan& u,
                                                 const SeparationMultipliers& multipliers);

// Multipliers for a method that has none in the augmented Lagrangian's form (direct: NLopt
// hands out none, Ipopt's are on another scaling of another constraint): gamma >= 0 on the
// pair-steps within `slack` m of touching, the least-squares fit that makes the projected
// gradient of Phi - sum gamma h smallest (h = r_i + r_l - ||s_i - s_l||, the augmented
// Lagrangian's form): Lawson-Hanson's active set while it is small, coordinate descent beyond,
// on at most 2000 pair-steps (the earliest). The measure at any gamma >= 0 bounds its best over
// multipliers from above, so a poorer fit never makes a plan look converged. A tiny weight rho
// keeps Evaluate's term on.
SeparationMultipliers EstimateSeparationMultipliers(const ControlProblem& problem,
                                                    const ControlPlan& u, double slack = 0.01);

}  // namespace trackcover::planners
