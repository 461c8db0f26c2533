#pragma once
// Track coverage by geometric transversals (section III of the paper): the detection
// probability P_d(i, j, t) of eq. 13-14, the objective J and its exact gradient.
//
// Two evaluators share one belief: CoverageModel::ExactPd is the reference (the heading/velocity
// cone integral of eq. 14 over the belief grid); FastCoverage precomputes the time-marginal
// density of X(t) at chosen times and integrates it over each disk, for planners that evaluate
// J thousands of times. docs/coverage.md gives the formulation and the measured agreement.
//
// All methods are const and thread-safe; both classes are cheap to copy (shared immutable data).
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim {

namespace coverage_detail {
struct FastCoverageAccess;  // sim's own builders of FastCoverage data (coverage/fast_data.hpp)
}

// positions[k][i] = s_i(t_k): K time rows of n sensor positions.
using NetworkPositions = std::vector<std::vector<Eigen::Vector2d>>;

struct CoverageSettings {
  double cell_size = 1.0;  // m, belief grid spacing
  double margin = 60.0;    // m added around the region on every side
  // Exact path: target spacing (m) of the quadrature nodes over segment origins x_j, and Gauss
  // nodes per smooth piece of the heading integral. 0 spacing: chosen from the belief.
  double exact_node_spacing = 0.0;
  int cone_nodes = 6;
  // Fast path: time marginals are convolved on a grid this many times coarser (1 or 2) and
  // interpolated back to the belief grid; 0 chooses 2 when x1's smallest standard deviation
  // spans at least 1.5 coarse cells (the beliefs are then band-limited for the coarse grid).
  int fast_coarsening = 0;

  // scenario.coverage where set; otherwise cell = min(r_min / 5, sigma_min / 3) (sigma_min:
  // x1's smallest standard deviation over the target groups) and margin = max(4 r_max, 10% of the
  // region's longer side).
  static CoverageSettings FromScenario(const Scenario& scenario);
};

class CoverageModel {
 public:
  // Pushes f_X1 through every interval; throws std::invalid_argument on an unusable model.
  // A scenario's target group `group` (its first by default), on the grid all groups share.
  static CoverageModel Build(const Scenario& scenario, int group = 0);
  static CoverageModel Build(const TargetModel& target, const Region& region,
                             const CoverageSettings& settings);

  const TargetModel& Target() const;
  const CoverageSettings& Settings() const;
  const GridGeometry& Grid() const;
  int NumIntervals() const;
  // f_X at the start t_j of interval j (0-based: Belief(0) is the paper's f_X1).
  const DensityGrid& Belief(int j) const;
  const std::vector<BeliefMass>& MassReport() const;
  double PrecomputeSeconds() const;

  // P_d for a sensor at s with radius r at time t in [T0, Tf] (eq. 14, the probability that
  // the target is in the disk at t); grad (if given) gets dP_d/ds, the exact derivative of the
  // value returned. Throws std::out_of_range for t outside [T0, Tf]; r <= 0 or a non-finite s
  // give 0. Only mass on the grid counts (MassReport says how much left it). In [0, 1] at any
  // radius, in bounded time: a disk holding all the mass the target can reach answers that
  // mass, and only nodes where the belief is not 0 are visited.
  double ExactPd(double t, const Eigen::Vector2d& s, double r,
                 Eigen::Vector2d* grad = nullptr) const;

  // J = (1/K) sum_k sum_i P_d(i, t_k) through ExactPd; grad (if given) gets dJ/ds_i(t_k) in
  // the shape of positions, per_time (if given) sum_i P_d(i, t_k).
  double ExactObjective(const std::vector<double>& times, const NetworkPositions& positions,
                        const std::vector<double>& radii, NetworkPositions* grad = nullptr,
                        std::vector<double>* per_time = nullptr) const;

  // The time-marginal density f_X(t) on the belief grid (heat maps, attractive potentials),
  // a few ms per call; FastCoverage::Density is the cheap per-step copy.
  DensityGrid MarginalDensity(double t) const;

  struct Impl;

 private:
  explicit CoverageModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
  friend class FastCoverage;
};

class FastCoverage {
 public:
  // Precomputes f_X(t_k) for every time on `threads` threads (0: all cores); the result does
  // not depend on the thread count. Throws std::out_of_range for a time outside [T0, Tf].
  FastCoverage(const CoverageModel& model, std::vector<double> times, int threads = 1);
  // From densities known otherwise (a particle belief's predictive, target_belief.hpp): one
  // per time, on `grid`, stored exactly as the constructor above stores the prior's (sharpened
  // for the disk edge, float, trimmed), on `threads` workers. pd_bound is the mass the
  // densities may hold (the expected number of targets: P_d is clamped to [0, pd_bound]).
  // Throws std::invalid_argument on mismatched sizes or a density on another grid.
  static FastCoverage FromDensities(const GridGeometry& grid, std::vector<double> times,
                                    std::vector<DensityGrid> densities, double pd_bound = 1.0,
                                    int threads = 1);
  // sum_g weights[g] parts[g]: the expected number of detections of several targets (counts
  // as weights). The parts must share the grid and the times (std::invalid_argument).
  static FastCoverage Sum(const std::vector<FastCoverage>& parts,
                          const std::vector<double>& weights);

  int NumTimes() const;
  const std::vector<double>& Times() const;

  // P_d at times[k]: the marginal integrated over the disk with a smooth edge about 2.4 cells
  // wide (docs/coverage.md). P_d is continuous in s and the gradient is exactly that of the
  // value returned (piecewise: it steps by ~1% across a 1/16-cell lattice for r up to ~10
  // cells, whose weights are tabulated on first use). Meant for r of at least two cells. The
  // value is clamped to [0, 1] (float rounding and the sharpened marginal's fringe move it by
  // ~1e-10), the gradient is left as the integral's. Summed marginals (Sum, FromDensities)
  // clamp to [0, PdBound()] instead: P_d is then the expected number of targets in the disk.
  double Pd(int k, const Eigen::Vector2d& s, double r, Eigen::Vector2d* grad = nullptr) const;

  // J = (1/K) sum_k sum_i P_d(i, t_k); positions is K x n (one row per time), radii has n
  // entries; grad and per_time as in CoverageModel::ExactObjective. Throws
  // std::invalid_argument on mismatched shapes.
  double Objective(const NetworkPositions& positions, const std::vector<double>& radii,
                   NetworkPositions* grad = nullptr, std::vector<double>* per_time = nullptr) const;

  // The stored f_X(times[k]): sharpened by -(h^2/8) lap f for the disk edge, so its variance is
  // h^2/4 smaller than MarginalDensity's; fine for heat maps and potentials.
  DensityGrid Density(int k) const;
  std::size_t MemoryBytes() const;  // the stored marginals (float, one trimmed box per time)
  double PrecomputeSeconds() const;
  double PdBound() const;  // 1 for one target's marginals

  struct Data;

 private:
  explicit FastCoverage(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  std::shared_ptr<const Data> data_;
  friend class CoverageField;  // tabulates P_d from the same marginals and stencils
  friend struct coverage_detail::FastCoverageAccess;
};

}  // namespace trackcover::sim
