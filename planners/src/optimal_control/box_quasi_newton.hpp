#pragma once
// Minimises a smooth function over a box by projected limited-memory BFGS with the two-metric
// projection of Bertsekas (1982): variables at a bound whose gradient pushes them outward are
// held there, the L-BFGS direction moves the others, and a backtracking Armijo search runs
// along the projected path (a steepest step, which spans the box, keeps halving while f falls,
// so it stops at the best point of that path rather than the first acceptable). Same stationary
// points as the projected gradient; on the cumulative-sum structure of control problems (dPhi/du_k
// sums the future) it needs far fewer iterations than a gradient step, whose conditioning grows
// like K^2.
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace trackcover::planners {

struct BoxQuasiNewtonSettings {
  int max_iterations = 200;
  int memory = 8;                // (s, y) pairs kept
  double tolerance_f = 1e-7;     // stop when |f change| / |f| stays below this for 3 iterations
  double tolerance_step = 1e-6;  // ... or when a step moves no variable by more than this
  // ... or when || P(x - grad) - x ||_inf is at most this (first-order optimal on the box; 0:
  // only where it is exactly 0).
  double tolerance_stationarity = 0.0;
  // Called after every accepted iteration with the largest variable change; the objective's
  // last evaluation was at the accepted point. Returning false ends the minimisation there
  // (not converged, `stopped`).
  std::function<bool(double largest_change)> on_iteration;
};

struct BoxQuasiNewtonResult {
  Eigen::VectorXd x;
  double f = 0.0;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
  bool stopped = false;         // on_iteration asked to stop
  std::vector<double> history;  // f after every accepted iteration (non-increasing)
};

// f(x, grad) returns f and, when grad is not null, fills it with df/dx.
using BoxObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* grad)>;

BoxQuasiNewtonResult MinimiseOnBox(const BoxObjective& f, Eigen::VectorXd x0, double lower,
                                   double upper, const BoxQuasiNewtonSettings& settings);

}  // namespace trackcover::planners
