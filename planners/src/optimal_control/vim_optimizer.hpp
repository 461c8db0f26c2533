#pragma once
// The variational iteration on the Euler-Lagrange conditions (eq. 19-26), made consistent
// (READING-NOTES 6): every iteration integrates the state forward from T0 and the costate
// backward from Tf (lambda(Tf) = 0), which gives dPhi/du_k = B_d^T lambda_{k+1} - 2 alpha u_k / K,
// and then corrects the control towards the conditions' fixed point
//   u = sat(K B_d^T lambda / (2 alpha))            (eq. 23 with the bounds of eq. 2).
// Three corrections (VimMethod) share that fixed point:
//  - kAdjointLbfgs (default): the costate (adjoint) gradient in a projected L-BFGS step
//    (box_quasi_newton.hpp), whose fixed points are exactly those of eq. 23 with the bounds.
//  - kHamiltonian: u <- u + beta (u* - u) with u* the Hamiltonian's maximiser, beta halved until
//    Phi rises (Armijo); with the paper's small alpha u* is bang-bang and the accepted beta is
//    small, so progress is slow.
//  - kPaper: the paper's iteration as written, eq. 26 on eq. 25 (paper_vim.hpp).
// The separation constraints enter through an augmented Lagrangian (control_problem.hpp) whose
// multipliers gamma are updated between rounds, its weight raised when progress is slow.
#include <functional>
#include <limits>
#include <vector>

#include "optimal_control/control_problem.hpp"
#include "optimal_control/first_order_optimality.hpp"
#include "optimal_control/paper_vim.hpp"

namespace trackcover::planners {

enum class VimMethod { kAdjointLbfgs, kHamiltonian, kPaper };

// Where a plan is, after an accepted iteration: iterations so far over every run and level,
// and the latest iterate's J on the planner grid, largest separation violation (m^2) and
// separation weight.
struct VimProgress {
  int iterations = 0;
  double coverage = 0.0;
  double violation = 0.0;
  double rho = 0.0;
};

struct VimSettings {
  VimMethod method = VimMethod::kAdjointLbfgs;
  PaperVimSettings paper;  // kPaper's own: its nested integrals, relaxation and tolerance
  // The first round, at the smallest weight, is where coverage is won; the later ones mostly
  // part the sensors and need far fewer iterations (measured on paper_fig5, docs/vim.md).
  int max_iterations = 300;                    // in the first augmented-Lagrangian round
  int round_iterations = 50;                   // in each later round
  int max_rounds = 10;                         // multiplier updates
  double tolerance_merit = 1e-6;               // relative change of Phi
  double tolerance_control = 1e-6;             // max |u change| per iteration
  double max_violation = kSeparatedViolation;  // m^2: separation counted as met at or below this
  // The first-order test (first_order_optimality.hpp) that `converged` means; with
  // stop_on_optimality a round also ends as soon as its stationarity is within the tolerance
  // (the separation's half of the test ends the rounds, at max_violation).
  OptimalityTolerances optimality;
  bool stop_on_optimality = true;
  // Coverage first: the first round barely separates (sensors may pass through one another on
  // the way to the belief's mass); the weight grows 10x per round that does not cut the
  // violation by 4x. 1/m^2 per step against P_d gradients of ~1e-3 per m.
  double initial_rho = 1e-5;
  // When that run ends below its start (J on the planner grid) or still violates separation,
  // RunVim starts again from the same guess at this weight, sensors apart from the first
  // iteration, and keeps the better run (0: never). Many sensors for the belief's mass stack
  // under coverage first and lose more parting than they won (paper_fig5, n = 50).
  double restart_rho = 1e-3;
  // ... and also when parting the sensors lost more than this fraction of the J its first
  // round found: a first round that stacks sensors on one peak, then a weight large enough to
  // part them, can throw them far from the mass (four sensors around a still target end at J
  // 0.002 against the first round's 3.6; the restart keeps 0.90).
  double restart_loss = 0.5;
  // false: the first run is that restart's, sensors apart from the first iteration at
  // restart_rho, and there is no other (with restart_rho 0 there is no such run, and coverage
  // first runs alone, as with true). From kKeepApartSensors
  // sensors on the coverage-first run stacks them and the restart is the run kept, so the vim
  // planner skips it there (`first_run=auto`; docs/vim.md, "Rules for large networks").
  bool coverage_first = true;
  double margin = 0.01;  // m kept beyond r_i + r_l, so a finite weight reaches c_il <= 0
  // Coarse to fine: when K is a multiple of coarse_steps above it, RunVim first solves the
  // problem with each control held K / coarse_steps intervals (ControlProblem::Coarsened: P_d at
  // the coarse times, separation at every time of K), then refines at K from that plan and its
  // multipliers, the refinement's first round getting refine_budget / (n K) iterations (100 at
  // n = 20, K = 500). One iteration at K = 500 reads five times the coverage tables of one at
  // K = 100, and the coarse plan is most of the way (docs/vim.md, "Coarse to fine").
  // coarse_steps = 0: a single level.
  int coarse_steps = 100;
  double refine_budget = 1e6;  // sensor-intervals, n K per iteration
  // Each evaluation split over this many threads (ControlProblem::SplitEvaluations): the same
  // plan bit for bit on any number.
  int threads = 1;
  // A round ends at an iterate that breaks the separation with J past kSeparatedCoverageBound
  // (RunVimOnce). The vim planner sets it from kKeepApartSensors sensors on only, so that
  // smaller networks plan as before issue 21.
  bool end_stacked_rounds = true;
  // Called after every accepted iteration (may be empty).
  std::function<void(const VimProgress&)> progress;
};

struct VimResult {
  ControlPlan controls;
  ProblemValue value;
  int iterations = 0;
  int rounds = 0;
  int evaluations = 0;     // of Phi and its gradient
  int levels = 1;          // 2: coarse to fine
  bool restarted = false;  // the restart at restart_rho ran (on some level), kept or not
  bool converged = false;  // optimality.Met(settings.optimality)
  // At the end: the augmented Lagrangian's at the final multipliers, and the separation's.
  FirstOrderOptimality optimality;
  double first_round_coverage = 0.0;  // J on the planner grid after the first round
  // Per accepted iteration (the first entry is the start, and each multiplier update adds one):
  std::vector<double> merit_history;           // Phi, non-decreasing within a round
  std::vector<double> coverage_history;        // J on the planner grid
  std::vector<double> violation_history;       // max c_il, m^2
  std::vector<double> control_change_history;  // max |u change| (0 for the start and updates)
  std::vector<double> stationarity_history;    // K || P(u + g) - u ||, at its multipliers
  std::vector<int> round_starts;               // index where each round begins
  SeparationMultipliers multipliers;           // at the end
};

// For FoVs that do not overlap, sum_i P_d(i, t) is the probability that some FoV holds the
// target, so J on the planner grid is at most 1: an iterate above that which breaks the
// separation has sensors sharing probability, stacked beyond what parting them can keep.
constexpr double kSeparatedCoverageBound = 1.0;

// One augmented-Lagrangian run from `initial` at settings.initial_rho (or from `multipliers`,
// their weight included, when given). It gives up after a later round whose J is below
// `give_up_below` while the separation is still violated: parting the sensors rarely wins
// coverage back, so RunVim's restart is then the better use of the time. A round ends as soon
// as an iterate that breaks the separation has J past kSeparatedCoverageBound: the weight was
// too small to keep the sensors from stacking, so it grows 10x, or, with a restart to go to,
// the run gives up there.
VimResult RunVimOnce(const ControlProblem& problem, ControlPlan initial,
                     const VimSettings& settings,
                     double give_up_below = -std::numeric_limits<double>::infinity(),
                     const SeparationMultipliers* multipliers = nullptr);
// Which of two runs from `start` RunVim keeps: ranked by being no worse than the start in J and
// in separation, then by being separated (max_violation), then by J. A baseline's start may
// itself cross FoVs (at n = 200 greedy's transits overlap by ~100 m^2): a run that keeps its J
// and cuts that to a few m^2 beats both the start and a separated run that ends below it.
bool RanksAbove(const ProblemValue& run, const ProblemValue& other, const ProblemValue& start,
                double max_violation);
// RunVimOnce, and the restart described at VimSettings::restart_rho; coarse to fine when
// VimSettings::coarse_steps applies. The result's histories and counts cover every run, in order.
VimResult RunVim(const ControlProblem& problem, ControlPlan initial, const VimSettings& settings);

}  // namespace trackcover::planners
