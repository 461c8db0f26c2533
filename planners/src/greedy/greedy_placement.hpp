#pragma once
// The site selection of `greedy` (paper ref. [24], Howard, Mataric & Sukhatme 2002: incremental
// self-deployment): sites are placed one at a time, each maximising the network's
// time-integrated detection probability given the sites already placed, subject to the
// FoV-separation constraint ||s_i - s_l|| >= r_i + r_l and to a communication range to an
// already placed site. Candidates come from a grid over the region; the best one is refined
// locally (compass search on the exact per-step objective) before it is accepted.
//
// J = (1/K) sum_k sum_i P_d(i, t_k) is a sum over sensors, so a site's marginal gain is its own
// time-integrated P_d column whatever the others are; the separation constraint is what makes
// that sum a probability (disjoint disks, READING-NOTES item 4), and it is enforced.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "greedy/arrival_table.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// kHorizon: the paper's greedy, a site is worth its coverage over all of (T0, Tf]; the vehicles
// are assigned afterwards by minimum total travel. kArrival: each placement is a (vehicle, site)
// pair, worth the coverage from the moment that vehicle can arrive (its flown J counts nothing
// before); the vehicle keeps that site, as in Howard et al., where each deployed node is a robot.
enum class GreedyValue { kArrival, kHorizon };

struct GreedyOptions {
  GreedyValue value = GreedyValue::kArrival;
  double grid_spacing = 2.5;      // m, coarse candidate grid (cell centres)
  double comm_range = 0.0;        // m to some already placed site; 0: unlimited
  double refine_tolerance = 0.1;  // m, the compass search's last step
  double control_weight = 1e-3;   // of the drive-to-site feedback, for the arrival times
  int threads = 1;                // for the one-off column precomputation
};

struct GreedyPlacement {
  std::vector<Eigen::Vector2d> sites;  // in placement order
  std::vector<int> vehicles;           // vehicle each site was placed for (kArrival), else -1
  std::vector<double> objective;       // J of the sites so far, after each placement
};

// Coarse columns sample P_d every this many seconds (rounded to whole steps): at a fixed site the
// P_d time profile is about (sigma + r) / target speed wide, over 0.5 s for Table I past the
// first seconds, so the sampled sum is close to the per-step sum. Accepted sites are valued
// per step exactly (per coverage time, on a re-plan's predictive sampled at this spacing).
inline constexpr double kGreedyBlockSeconds = 0.5;

// Everything of the scenario the placement reuses across initial conditions: the candidates'
// time-integrated P_d (sampled every `stride` world steps) and the arrival-time tables.
class GreedyPrecomputation {
 public:
  GreedyPrecomputation(const sim::FastCoverage& world_steps, const sim::Scenario& scenario,
                       const GreedyOptions& options);

  // The same arrival tables with candidates every `grid_spacing` m valued on `coverage`
  // instead, whose time j stands for the steps_per_time world steps that end
  // (j + 1) steps_per_time steps after the placement starts: a closed-loop re-plan's predictive
  // over the remaining horizon, placed from where the vehicles are then (arrival counted from
  // there, as from rest).
  GreedyPrecomputation Revalued(const sim::FastCoverage& coverage, int steps_per_time,
                                double grid_spacing) const;

  // Sites for `scenario`'s sensors from `starts`: the scenario may differ from the one given
  // to the constructor only in its seed and in which of the precomputed sensor kinds (FoV
  // radius, dynamics) it holds, and how many.
  // on_site (when given) hears of every placement: sites placed so far and their J.
  GreedyPlacement Place(
      const sim::Scenario& scenario, const std::vector<Eigen::Vector2d>& starts,
      const std::function<void(int placed, double objective)>& on_site = {}) const;

 private:
  struct Column {
    int first_block = 0;       // blocks before it hold no coverage
    std::vector<double> tail;  // tail[b - first_block] = sum over steps of blocks >= b
  };
  // A sensor's precomputed kind: FoV radius index and arrival table index.
  struct Kind {
    int radius = 0;
    int table = -1;
  };
  // candidates_ every h m over the region (cell centres).
  void PlaceCandidates(double h);
  // values_ from coverage_, stride_ and steps_per_time_.
  void ValueColumns();
  // The first coverage index a value counts from world step first_step (1-based) on.
  int TimeIndex(int first_step) const;
  Kind KindOf(const sim::SensorSpec& sensor) const;
  double ColumnValue(int radius_index, int candidate, int first_step) const;
  double ExactValue(int radius_index, const Eigen::Vector2d& site, int first_step) const;
  // First world step (1-based) whose P_d counts for a sensor of `kind` driving from `start`.
  int FirstStep(const Kind& kind, const Eigen::Vector2d& start, const Eigen::Vector2d& site) const;

  sim::FastCoverage coverage_;  // shares the context's (or the predictive's) marginals
  GreedyOptions options_;
  sim::Region region_;
  double time_step_ = 0.1;
  int steps_ = 0;                            // coverage times: K in open loop
  int steps_per_time_ = 1;                   // world steps each coverage time stands for
  int stride_ = 1;                           // coverage times per column block
  std::vector<Eigen::Vector2d> candidates_;  // row-major: y outer, x inner
  int candidate_columns_ = 0;                // candidates per row
  double candidate_spacing_ = 0.0;           // m between neighbouring candidates
  std::vector<double> radii_;                // distinct FoV radii
  // What ValueColumns computes, behind a pointer: Revalued copies the rest of Setup's
  // precomputation at every closed-loop re-plan and replaces these, so they are never copied.
  struct Values {
    std::vector<std::vector<Column>> columns;  // [radius][candidate]
    // columns[radius][candidate].tail.front(), contiguous, and the candidates by it, largest
    // first: a site's value never exceeds its total, so Place's scan, for every free vehicle in
    // every round (n^2 C at n = 200), stops at the first total below the best value found.
    std::vector<std::vector<double>> totals;
    std::vector<std::vector<int>> by_total;
  };
  std::shared_ptr<const Values> values_;
  std::vector<sim::VehicleDynamics> dynamics_;               // distinct dynamics (kArrival only)
  std::shared_ptr<const std::vector<ArrivalTable>> tables_;  // one per dynamics_
};

}  // namespace trackcover::planners
