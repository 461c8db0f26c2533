#pragma once
// The SNMP optimal-control problem (eq. 16-17) on a planner time grid, shared by the VIM and
// direct planners: maximise
//   Phi(u) = (1/K) sum_{k=1..K} [ sum_i P_d(s_i(t_k), t_k) - alpha |u_{k-1}|^2 - AL_k ]
// over piecewise-constant controls |u| <= 1 with exact ZOH dynamics, where AL_k is the
// augmented-Lagrangian term of the FoV-separation constraints
//   c_il = (r_i + r_l)^2 - ||s_i - s_l||^2 <= 0.
// The gradient comes from the discrete Euler-Lagrange (costate) recursion, integrated backward
// from Tf, which is O(n K) per evaluation (the paper's nested integrals as running sums).
// Separation is required at `separation_substeps` evenly spaced times inside every control
// interval (the world's steps, when a control is held for several), not only at its ends:
// two sensors passing one another can touch in between. A pair that starts closer than
// r_i + r_l cannot part at once: until it can, the distance it must keep grows from its start
// at half the rate the vehicles surely reach, so the constraint is always one a control meets.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "optimal_control/work_split.hpp"
#include "trackcover/planners/context.hpp"
#include "trackcover/sim/coverage_field.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/vehicle.hpp"

namespace trackcover::planners {

using ControlPlan = std::vector<std::vector<Eigen::Vector2d>>;  // [k][i], k = 0..K-1

// m^2: a plan whose largest separation violation is at most this counts as separated.
constexpr double kSeparatedViolation = 1e-3;

// The plan with each control held `factor` intervals: the means of u's blocks of `factor`
// (the last block may be shorter: the mean of what it holds), and back, each control repeated
// `factor` times, the first `steps` intervals kept.
ControlPlan BlockMeans(const ControlPlan& u, int factor);
ControlPlan Repeated(const ControlPlan& coarse, int factor, int steps);

// The augmented Lagrangian of the separation constraints, written in distance,
//   h_il = r_i + r_l + margin - ||s_i - s_l|| <= 0 (m),
// the same feasible set as eq. 16's c_il <= 0 (plus a margin). In metres, the push apart does
// not vanish as two sensors meet, as dc/ds = -2 (s_i - s_l) does; the margin lets a finite
// weight reach c_il <= 0 exactly. rho = 0 turns the term off. Only active pairs keep a gamma.
struct SeparationMultipliers {
  double rho = 0.0;     // 1/m^2 per step
  double margin = 0.0;  // m
  // (key, gamma) sorted by key: the bits of separation-time row m, then of i, then of l
  // (i < l), so by row, then pair, and Evaluate walks them row by row beside the near pairs.
  std::vector<std::pair<std::uint64_t, double>> gamma;
};

struct ProblemValue {
  double merit = 0.0;          // Phi
  double coverage = 0.0;       // J on the planner grid: (1/K) sum_k sum_i P_d
  double control_cost = 0.0;   // (1/K) sum_k alpha |u_k|^2
  double penalty = 0.0;        // (1/K) sum_k AL_k
  double max_violation = 0.0;  // max c_il over the separation times (clipped at 0), m^2
};

// Evaluate reuses buffers of the object: use one problem from one thread at a time (a copy has
// buffers of its own, and shares the work split).
class ControlProblem {
 public:
  // P_d comes from context's coverage fields on a grid of `grid_steps` uniform times (one per
  // sensor radius of `scenario`): index first_step + k - 1 is t_k of this problem.
  ControlProblem(const PlanningContext& context, const sim::Scenario& scenario,
                 std::span<const Eigen::VectorXd> initial_states, int grid_steps, int first_step,
                 int steps, double alpha, int separation_substeps = 1);
  // P_d from `fields` instead, one per sensor in sensor order (sensors of one radius share
  // one), whose time index k is t_{k+1} of this problem: `steps` intervals of `step_seconds`
  // from the initial states. A closed-loop re-plan's predictive, built by the caller; the
  // problem and its copies keep the fields alive. Throws std::invalid_argument when a field's
  // radius is not its sensor's or it has fewer than `steps` times.
  ControlProblem(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> initial_states,
                 std::vector<std::shared_ptr<const sim::CoverageField>> fields, double step_seconds,
                 int steps, double alpha, int separation_substeps = 1);

  int NumVehicles() const { return n_; }
  int NumSteps() const { return steps_; }
  double StepSeconds() const { return dt_; }
  const sim::DiscreteDynamics& Dynamics(int i) const { return discrete_[i]; }
  // Vehicle i's ZOH over the first (j + 1) / h of a step, j = 0..h-1 (j = h - 1: Dynamics(i)).
  const sim::DiscreteDynamics& PartialDynamics(int i, int j) const { return partial_[i][j]; }

  int SeparationSubsteps() const { return substeps_; }
  // Evaluate's work split over split->Parts() threads (by vehicles for the state and costate,
  // by control intervals for coverage and separation); the sums are added in the one-thread
  // order, so the value and gradient are the same bits on any number of threads.
  void SplitEvaluations(std::shared_ptr<WorkSplit> split);

  // Positions at the separation times: row k * h + j is t_k + (j + 1) (t_{k+1} - t_k) / h.
  sim::NetworkPositions FineRollout(const ControlPlan& u) const;
  // Phi and, if grad is given, dPhi/du (the costate is returned through `costate_b`, the
  // per-step B_d^T lambda_{k+1} products, when asked for: VIM's control law needs it).
  ProblemValue Evaluate(const ControlPlan& u, const SeparationMultipliers& multipliers,
                        ControlPlan* grad = nullptr, ControlPlan* costate_b = nullptr) const;
  // dPhi/ds_i at the separation times, [m * n + i] (row m as in FineRollout), of the latest
  // Evaluate that computed a gradient: what the costate integrates (eq. 22's g, separation
  // included). The paper's VIM integrates it itself (paper_vim.hpp).
  const std::vector<Eigen::Vector2d>& StateGradient() const { return scratch_gradient_; }
  // gamma <- max(0, gamma + rho h) for every pair that is active or violated.
  void UpdateMultipliers(const ControlPlan& u, SeparationMultipliers& multipliers) const;
  // max c_il (m^2, clipped at 0) over the separation times of the plan u, against the
  // distance imposed there (r_i + r_l, or less while a pair that starts too close parts).
  double MaxViolation(const ControlPlan& u) const;
  // From this many sensors on the near pairs of a separation time are found in square cells as
  // wide as the reach, O(n) a row, where the x sweep's window holds a share of all sensors,
  // O(n^2) a row in a region of fixed size: a vim plan of n = 1000 1.28x faster, of n = 200 no
  // faster (docs/benchmarks.md). Below it every sum adds in the sweep's order, as before.
  static constexpr int kCellSearchSensors = 400;
  void SetCellSearchSensors(int sensors) { cell_search_sensors_ = sensors; }  // tests
  // The distance pair (i, l), i < l, must keep at separation-time row m.
  double Required(int m, int i, int l) const;

  const std::vector<double>& Radii() const { return radii_; }
  // P_d of sensor i at t_{k+1} of this problem (k = 0..steps-1), as Evaluate sees it.
  double Pd(int k, int i, const Eigen::Vector2d& s, Eigen::Vector2d* grad = nullptr) const {
    return fields_[i]->Pd(FieldTime(k), s, grad);
  }

  // The same problem with each control held for `factor` of these intervals: steps / factor
  // intervals, P_d at every factor-th time of this problem, separation at the same times as
  // here (so the separation rows, and a multiplier's key, mean the same in both). A plan of the
  // coarse problem, each control repeated `factor` times, is a plan of this one with the same
  // trajectory. It shares this problem's coverage fields (no precomputation).
  bool CanCoarsen(int factor) const;  // factor > 1 divides the steps and the first step
  ControlProblem Coarsened(int factor) const;
  std::span<const Eigen::VectorXd> InitialStates() const { return initial_; }
  double Alpha() const { return alpha_; }

  // SeparationMultipliers' keys: row m, pair (i, l), i < l.
  // Bit fields, not (m n + i) n + l: the same order, and decoding a key (once per multiplier
  // per evaluation, 10^5 of them at n = 200) takes shifts instead of three 64-bit divisions.
  static constexpr int kPairBits = 17;  // sensors < 2^17 (the limit is 10^5)
  static constexpr std::uint64_t kPairMask = (std::uint64_t{1} << kPairBits) - 1;
  static std::uint64_t Key(int m, int i, int l) {
    return (static_cast<std::uint64_t>(m) << (2 * kPairBits)) |
           (static_cast<std::uint64_t>(i) << kPairBits) | static_cast<std::uint64_t>(l);
  }
  struct PairRow {
    int m, i, l;
  };
  static PairRow Unkey(std::uint64_t key) {
    return {static_cast<int>(key >> (2 * kPairBits)),
            static_cast<int>((key >> kPairBits) & kPairMask), static_cast<int>(key & kPairMask)};
  }

 private:
  // What both public constructors share: everything but the fields.
  ControlProblem(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> initial_states,
                 double step_seconds, int first_step, int steps, double alpha,
                 int separation_substeps);
  // Scratch of the x-sweep: the sensors in x order, carried from one separation time to the
  // next, their coordinates in that order, and a list of partners.
  // ... and of the cell search: each row's sensors by cell, cell by cell.
  struct Sweep {
    std::vector<int> order;
    std::vector<double> x, y;
    std::vector<int> close;  // one sensor's partners within reach, in sweep order
    std::vector<int> cell_of, cell_first, cell_fill, members;
  };
  // Calls f(i, l, d2, required) for every pair whose FoVs are within `slack` metres of
  // touching at separation-time row m: d2 the sensors' squared distance, required what
  // Required(m, i, l) returns. Below cell_search_sensors_ sensors by a sweep in x (`sweep`
  // carries the x order from one row to the next), from there on by CellPairs: the same pairs,
  // in another order (so other last bits of the sums over them).
  template <typename F>
  void ForNearPairs(int m, const Eigen::Vector2d* row, double slack, Sweep& sweep, F&& f) const;
  template <typename F>
  void CellPairs(int m, const Eigen::Vector2d* row, double slack, Sweep& sweep, F&& f) const;
  // The coverage field's time index of t_{k+1}: this problem's grid coarsens the field's by
  // stride_.
  int FieldTime(int k) const { return (first_step_ + k + 1) * stride_ - 1; }
  // discrete_ and partial_ from dynamics_, dt_ and substeps_.
  void Discretise();
  // ramps_ and ramp_rows_ from the starts, the radii and the separation times.
  void BuildRamps();
  // The separation-time positions, row-major: fine[m * n + i].
  void FlatRollout(const ControlPlan& u, std::vector<Eigen::Vector2d>& fine) const;
  // ... of vehicles first .. last - 1, into fine (rows of n).
  void RolloutVehicles(const ControlPlan& u, int first, int last, Eigen::Vector2d* fine) const;
  // job(part, parts) on every part of the split (part 0, of 1, without one).
  void RunParts(const std::function<void(int part, int parts)>& job) const;
  struct PartScratch;  // one part's sweep, marks and penalty terms (control_problem.cpp)
  int n_;
  int steps_;
  int stride_ = 1;  // field times per interval
  int substeps_;
  int first_step_;
  double dt_;
  double alpha_;
  double max_radius_;
  std::vector<double> radii_;
  std::vector<Eigen::VectorXd> initial_;
  std::vector<sim::VehicleDynamics> dynamics_;
  std::vector<sim::DiscreteDynamics> discrete_;
  std::vector<std::vector<sim::DiscreteDynamics>> partial_;  // [i][j]: over (j + 1) / h of a step
  // Required distance per row while a pair (i, partner > i) that starts too close parts:
  // ramp r at row m < ramp_rows_ is ramp_values_[m * ramps_.size() + r] (r_i + r_l once it has
  // parted). Vehicle i's ramps are ramps_[ramps_first_[i], ramps_first_[i + 1]), a few at most,
  // so Required scans them (a hash look-up per near pair was 13% of an evaluation at n = 5000).
  struct Ramp {
    int partner;
  };
  std::vector<int> ramps_first_;
  std::vector<Ramp> ramps_;
  std::vector<double> ramp_values_;
  int ramp_rows_ = 0;  // the longest ramp: every pair keeps r_i + r_l from this row on
  int cell_search_sensors_ = kCellSearchSensors;
  std::vector<const sim::CoverageField*> fields_;  // per sensor, owned by the context or by:
  std::vector<std::shared_ptr<const sim::CoverageField>> owned_fields_;
  // Evaluate's buffers, kept between calls: they exceed glibc's mmap threshold, so fresh ones
  // cost a map, page faults and zeroing every call. So one problem serves one thread at a time.
  mutable std::vector<Eigen::Vector2d> scratch_positions_;
  mutable std::vector<Eigen::Vector2d> scratch_gradient_;
  mutable std::vector<double> scratch_coverage_, scratch_control_;  // per (k, i)
  // Per part; shared_ptr because PartScratch is defined in the .cpp. A copy of the problem
  // must not share them, so copies start without (ScratchParts' copy is empty).
  struct ScratchParts : std::vector<std::shared_ptr<PartScratch>> {
    ScratchParts() = default;
    ScratchParts(const ScratchParts&) : std::vector<std::shared_ptr<PartScratch>>() {}
    ScratchParts& operator=(const ScratchParts&) {
      clear();
      return *this;
    }
  };
  mutable ScratchParts scratch_parts_;
  std::shared_ptr<WorkSplit> split_;
};

}  // namespace trackcover::planners
