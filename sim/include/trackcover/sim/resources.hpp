#pragma once
// Size limits, checked before any heavy work: a scenario or an option that would need more
// memory or time than this project's machines have (2 cores, 24 GiB shared by several jobs) is
// refused, saying what to change. Every limit is defined here once, with its reason; the
// estimates are upper bounds and their formulas are in docs/hardening.md ("Resource limits").
#include <optional>
#include <string>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

namespace limits {
// Estimated peak memory of one trackcover process: a third of the 24 GiB machine, which two or
// three jobs share. The estimates bound real use from above.
inline constexpr double kMemoryBytes = 8.0 * 1024 * 1024 * 1024;
// Vehicles in one scenario: placing uniform starts and checking explicit ones compare every
// pair, ~10^10 distance tests at 10^5 (tens of seconds); Box2D holds ~1 KB per body.
inline constexpr double kMaxSensors = 1e5;
// World work n K s (vehicles x steps x Box2D sub-steps per step): ~1.8e6 vehicle-steps/s at
// n = 1000 on one core (README), so 10^10 is about 1.5 h.
inline constexpr double kMaxVehicleSubSteps = 1e10;
// Hulls smaller than this are below what Box2D resolves (linear slop 0.005 m) and need
// millions of sub-steps per world step (a sub-step moves a hull at most its diameter).
inline constexpr double kMinHullRadius = 0.01;
// Belief grid nodes (region plus margin over the cell size): grid indices are ints, and a
// box of them all is 1.6 GB as doubles.
inline constexpr double kMaxGridNodes = 2e8;
// Heading x speed quadrature nodes of one interval's displacement kernel, each one deposit:
// 10^8 take seconds and keep the node counts far inside int.
inline constexpr double kMaxKernelNodes = 1e8;
// Sub-samples per axis of a belief cell where x1's smallest standard deviation is under 1.5
// cells (the start is cell-averaged, sub^2 samples per node): 10^4 is 10^8 per node.
inline constexpr double kMaxGaussianSubsamples = 1e4;
// Grid cells the target may move in one interval: the kernel's offsets are ints, and 10^8
// cells is 10^5 km at a 1 m cell, far beyond any region.
inline constexpr double kMaxReachCells = 1e8;
}  // namespace limits

// What a scenario needs, from its sizes alone (nothing is allocated).
struct ResourceEstimate {
  double grid_nodes = 0.0;                // belief grid, nx ny
  double kernel_nodes = 0.0;              // largest displacement-kernel quadrature of one interval
  int kernel_interval = 0;                // ... and its interval
  double reach_cells = 0.0;               // largest displacement of one interval, in grid cells
  int reach_interval = 0;                 // ... and its interval
  double belief_bytes = 0.0;              // beliefs, their splines and one builder's scratch
  double vehicle_substeps = 0.0;          // n K s (s: Box2D sub-steps per step, 1 when unknown)
  double mission_bytes = 0.0;             // a mission record and its CSV text, for `num_targets`
  double marginal_bytes = 0.0;            // FastCoverage at `marginal_times` uniform times
  double scratch_bytes_per_thread = 0.0;  // one marginal builder's buffers
};

// `num_targets` sampled tracks flown; `marginal_times` time marginals precomputed (0: none).
ResourceEstimate EstimateResources(const Scenario& scenario, double num_targets = 1,
                                   double marginal_times = 0);

// Throws ScenarioError at the scenario key to change (scenario.Where) when the scenario itself
// passes a limit: sensors, world work, belief grid, kernels, one mission's record.
void CheckScenarioResources(const Scenario& scenario);

// Throws ScenarioError (at time_step, or coverage.cell_size) when FastCoverage at `num_times`
// uniform times on `threads` workers would pass the memory limit.
void CheckMarginalTable(const Scenario& scenario, int num_times, int threads);

// Throws ScenarioError (at coverage.cell_size) when a planner's P_d fields (CoverageField, one
// per radius) of `field_bytes` in all, beside FastCoverage at `num_times` uniform times, would
// pass the memory limit.
void CheckCoverageField(const Scenario& scenario, int num_times, double field_bytes);

// "1.5e+10" style counts and "9.3 GiB" style sizes for messages.
std::string DescribeCount(double count);
std::string DescribeBytes(double bytes);

}  // namespace trackcover::sim
