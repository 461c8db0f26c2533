#pragma once
// What the closed-loop planners read instead of the prior: the predictive density of the
// targets' positions from the belief the world keeps (sim::PredictiveCoverage), on a grid and
// at times of the planner's choosing.
#include <cstdint>
#include <span>
#include <vector>

#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// The seed of the predictive's future maneuver draws for a re-plan at world step `step` of a
// mission of `scenario_seed`: the same whatever the thread count or the other planners.
std::uint64_t PredictiveSeed(std::uint64_t scenario_seed, int step);

// The closed-loop planners' predictive grid: the belief grid's extent (at least) at cell
// `cell`, or, for cell 0, at the smallest FoV radius / kPredictiveCellsPerRadius (the fast disk's
// edge is 2.4 cells wide), and never finer than the belief grid; the same origin, fewer nodes.
inline constexpr double kPredictiveCellsPerRadius = 2.5;
sim::GridGeometry PredictiveGrid(const sim::Scenario& scenario, const sim::GridGeometry& belief,
                                 double cell = 0.0);

// t_{min(from_step + j stride, K)} for j = 1..count: times on the world's steps, none past Tf.
std::vector<double> StepTimes(const sim::Scenario& scenario, int from_step, int stride, int count);

// The belief's predictive at `times` (each >= observation.time) on `grid`, summed over the
// targets. Throws std::logic_error when the observation carries no belief: a closed-loop
// planner flown by a world that keeps none (sim::Planner::UsesBelief) is a caller's error.
// With planned_looks (one list per time), each particle's mass at a time is reduced by the
// planned looks before it that would see it (sim::PredictiveCoverage's second form).
sim::FastCoverage ObservedPredictive(const sim::Observation& observation,
                                     const sim::GridGeometry& grid, std::vector<double> times,
                                     std::uint64_t scenario_seed,
                                     std::span<const std::vector<sim::Look>> planned_looks = {});

}  // namespace trackcover::planners
