#pragma once
// Size and work limits, checked before any heavy work: a scenario or an option that would need
// more memory or time than one trackcover process plans for is refused, saying what to change.
// This is the one home of every such limit (scenario, planner, Monte-Carlo and rendering), each
// defined once with its reason; the estimates are upper bounds and their formulas are in
// docs/hardening.md ("Resource limits"). Only the CLI11 ranges of option values stay in
// tools/command_line.cpp, which links no library of ours: they bound the values an option may
// take, and the limits here refuse far less.
#include <optional>
#include <string>

#include "trackcover/sim/scenario.hpp"

namespace trackcover::sim {

namespace limits {
// The memory budget: the estimated peak memory one trackcover process plans for, so two or three
// jobs share a typical 16-32 GiB workstation. Every memory check compares its estimate, an upper
// bound on real use, with this.
inline constexpr double kMemoryBytes = 8.0 * 1024 * 1024 * 1024;

// Input limits (every file the program reads, sim/input_files.hpp).
// Bytes of a scenario file: the largest real one, 10^5 explicit starts, is about 3 MB; yaml-cpp
// takes up to ~100 bytes of memory per byte (16 MiB of `- [1.5, 2.5]` lines: 1.7 GB and 19 s
// here before the refusal). Read through a stream up to one byte past it, so /dev/zero or a
// FIFO is refused as well.
inline constexpr double kMaxScenarioFileBytes = 16.0 * 1024 * 1024;

// Scenario limits (the loader, EstimateResources and CheckScenarioResources).
// Vehicles in one scenario: placing uniform starts and checking explicit ones compare every
// pair, ~10^10 distance tests at 10^5 (tens of seconds); Box2D holds ~1 KB per body.
inline constexpr double kMaxSensors = 1e5;
// World work n K s (vehicles x steps x Box2D sub-steps per step): ~1.8e6 vehicle-steps/s at
// n = 1000 on one core (README), so 10^10 is about 1.5 h.
inline constexpr double kMaxVehicleSubSteps = 1e10;
// Hulls smaller than this are below what Box2D resolves (linear slop 0.005 m) and need
// millions of sub-steps per world step (a sub-step moves a hull at most its diameter).
inline constexpr double kMinHullRadius = 0.01;

// Vehicles (the loader, at sensors[g].dynamics; vehicle.hpp computes what is compared).
// State dimension of an lti model: the checks below, every step of every vehicle and the
// planners' Riccati recursion (up to 1e5 iterations) cost nx^2 to nx^3; a rigid body in 3D has
// 12 states, and 16 keep each of these under a second.
inline constexpr int kMaxStateDim = 16;
// State growth over the horizon, exp(max Re lambda(A) (tf - t0)): an unstable mode multiplies
// every disturbance (a contact's push, Box2D's float rounding) by up to this much, the
// saturated input holds such a vehicle only near its equilibrium, and once it has run out of
// the region its state grows unchecked: A = 0.3 I over paper_fig5's 50 s (3e6) sent vehicles
// through the walls and Box2D's sub-steps per step grew with them until the run hung. At 1e3
// a disturbance stays within three orders of magnitude and the sub-steps within the world work.
inline constexpr double kMaxStateGrowth = 1e3;
// Box2D sub-steps per world step, ceil(v_max dt / min(2 h, 1 m)) with v_max the model's top
// speed over the horizon (TopSpeedBound): each is a full Box2D step of every body (its
// time-of-impact solver included), and the count is an int; a million per step is already
// hours at any useful horizon.
inline constexpr double kMaxSubStepsPerStep = 1e6;
// World steps K = (tf - t0) / time_step: keeps K an int; the memory and work limits refuse far
// fewer in practice.
inline constexpr double kMaxSteps = 1e8;
// Rejection sampling of uniform starts gives up after this many draws per vehicle: the region is
// then so full that a uniform placement is no longer what the user asked for.
inline constexpr int kMaxPlacementAttempts = 10000;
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

// Targets of one scenario (the counts of `targets:` summed): each is a track the world moves
// and tests against every FoV at every step, and in closed loop a belief updated with every
// look; 10^4 keep that under ~10^9 tests per mission at paper_fig5's sizes, and the counts ints.
inline constexpr double kMaxTargets = 1e4;
// Particles of one target's belief (belief.particles): 10^7 at 48 B each (plus a resampling
// copy) is ~1 GB per target, and every look of every step visits each particle.
inline constexpr double kMaxBeliefParticles = 1e7;
// The beliefs' particles of all targets, particles x targets x kBeliefBytesPerParticle:
// kept under a quarter of the memory budget, which the coverage tables and the mission record
// share.
inline constexpr double kBeliefBytesPerParticle = 2 * 48 + 8;  // particle, resampling copy, weight
inline constexpr double kMaxBeliefBytes = kMemoryBytes / 4;
// Particle-look evaluations of one mission's beliefs, particles x targets x sensors x steps
// (each look tests every particle of every target; ~2 ns each here): 10^11 is a few minutes.
inline constexpr double kMaxBeliefWork = 1e11;
// Bytes of the belief snapshots a rendered mission records (MissionRecord::beliefs): beyond
// it `run --video` records them every few steps instead of every step (paper_fig5 at 2000
// particles: 48 MB for all 500 steps).
inline constexpr double kMaxBeliefSnapshotBytes = 512.0 * 1024 * 1024;
// Expected false detections per sensor and step (sensors[g].false_alarm_rate): at 10 a sensor
// reports on all but e^-10 of its steps, so its looks say nothing, and each false alarm is an
// event in the mission record (n K rate of them).
inline constexpr double kMaxFalseAlarmRate = 10.0;

// Coverage precomputation work, in multiply-adds: the belief chain (CoverageModel::Build,
// checked at load), the time marginals (FastCoverage, CheckMarginalTable) and the planners' P_d
// fields (CoverageField, CheckCoverageField), each check adding what comes before it. They run
// at ~4e9 a second on one core here (paper_fig5: 1.4e9 + 7.4e9 at K = 500, 2.3 s), so 1e12 is
// about four minutes; the work grows as the cell's inverse fourth power (0.25 m cells on
// paper_fig5: 1.2e12 at K = 500, 0.05 m (fov_radius 0.25): 1.4e14).
inline constexpr double kMaxCoverageWork = 1e12;

// Planner limits (checked by the registry's Validate, before any work).
// NLP variables (K (nx + 2) per vehicle) Ipopt is given at most: its sparse factorisation
// grows faster than linearly (n = 5, K = 100: 2000 variables, ~70 s on this machine) and its
// indices are ints; 2e5 already means hours.
inline constexpr double kMaxDirectVariables = 2e5;

// Monte-Carlo limits (eval's run request).
// Sampled track positions of one Monte-Carlo run, conditions x planners x M x (K + 1): each is
// drawn and tested against every FoV, ~20 ns on this machine, so 10^11 is about half an hour
// per core.
inline constexpr double kMaxTrackSteps = 1e11;
// Plans of one Monte-Carlo run, conditions x planners: vim takes seconds per plan on
// paper_fig5, so 10^5 is days even when most planners are cheap.
inline constexpr double kMaxPlans = 1e5;
// Bytes per planner, condition and step of the Monte-Carlo outcomes kept for the outputs
// (counts and P_d sums), and per sampled track and step of one worker's track table.
inline constexpr double kOutcomeStepBytes = 40;
inline constexpr double kTrackStepBytes = 16;
// ... and per planner, condition and sampled target (its first report and kept steps).
inline constexpr double kOutcomeTargetBytes = 16;
// World steps of a run's closed-loop missions, conditions x closed-loop planners x M x K: one
// step of paper_fig5's 20 vehicles takes ~25 us with a planner that does not re-plan, so 10^10
// is days per core.
inline constexpr double kMaxMissionSteps = 1e10;

// Rendering limits (the CLI's --video, --frames, --fps and --size).
// Rendering work: frames x pixels. One 1280x720 frame takes ~5.8 ms to draw and encode here
// (docs/render.md), so 10^12 pixels (~1.1e6 such frames) is about 1.7 h.
inline constexpr double kMaxRenderPixels = 1e12;
// PNG frames written by --frames: ~0.1-0.3 MB each at 1280x720, so 10^5 is tens of GB.
inline constexpr double kMaxPngFrames = 1e5;
// Frame width and height of --size, in pixels: at 8192x8192 a frame's RGBA buffer and its
// read-back copy already take 512 MiB (the renderer itself accepts up to 16384), and sides of
// at least 16 keep a frame from being degenerate.
inline constexpr int kMinFrameSide = 16;
inline constexpr int kMaxFrameSide = 8192;
// Frames per second of --fps: far above any video's rate; kMaxRenderPixels bounds the work.
inline constexpr int kMaxFps = 1000;
}  // namespace limits

// What a scenario needs, from its sizes alone (nothing is allocated).
struct ResourceEstimate {
  double grid_nodes = 0.0;                // belief grid, nx ny
  double kernel_nodes = 0.0;              // largest displacement-kernel quadrature of one interval
  int kernel_interval = 0;                // ... and its interval
  int kernel_group = 0;                   // ... of this target group
  double reach_cells = 0.0;               // largest displacement of one interval, in grid cells
  int reach_interval = 0;                 // ... and its interval
  int reach_group = 0;                    // ... of this target group
  double belief_bytes = 0.0;              // beliefs, their splines and one builder's scratch
  double vehicle_substeps = 0.0;          // n K s (s: Box2D sub-steps per step, 1 when unknown)
  double mission_bytes = 0.0;             // a mission record and its CSV text, for `num_targets`
  double marginal_bytes = 0.0;            // FastCoverage at `marginal_times` uniform times
  double scratch_bytes_per_thread = 0.0;  // one marginal builder's buffers
  double belief_work = 0.0;    // multiply-adds of the belief chain (CoverageModel::Build)
  double marginal_work = 0.0;  // ... of FastCoverage at `marginal_times` uniform times
};

// `num_targets` sampled tracks flown; `marginal_times` time marginals precomputed (0: none).
ResourceEstimate EstimateResources(const Scenario& scenario, double num_targets = 1,
                                   double marginal_times = 0);

// Throws ScenarioError at the scenario key to change (scenario.Where) when the scenario itself
// passes a limit: sensors, world work, belief grid, kernels, one mission's record.
void CheckScenarioResources(const Scenario& scenario);

// Throws ScenarioError (at belief.particles, or targets / sensors) when a mission that keeps a
// belief of each of `num_targets` targets would pass limits::kMaxBeliefBytes or kMaxBeliefWork.
void CheckBeliefResources(const Scenario& scenario, double num_targets);

// Throws ScenarioError (at time_step, or coverage.cell_size) when FastCoverage at `num_times`
// uniform times on `threads` workers (0: all cores) would pass the memory or the work limit, or
// InputError naming `threads_option` when it would fit on one thread and the threads' buffers
// are what does not.
void CheckMarginalTable(const Scenario& scenario, int num_times, int threads,
                        const std::string& threads_option = "--threads");

// Throws ScenarioError (at coverage.cell_size) when a planner's P_d fields (CoverageField, one
// per radius) of `field_bytes` and `field_work` multiply-adds in all, beside FastCoverage at
// `num_times` uniform times, would pass the memory or the work limit.
void CheckCoverageField(const Scenario& scenario, int num_times, double field_bytes,
                        double field_work = 0.0);

// An upper bound of the bytes of one P_d field of `radius` at `num_times` uniform times
// (CoverageField), from the scenario's sizes alone, as the marginal table's estimate is.
double EstimateCoverageFieldBytes(const Scenario& scenario, int num_times, double radius);

// "1.5e+10" style counts and "9.3 GiB" style sizes for messages.
std::string DescribeCount(double count);
std::string DescribeBytes(double bytes);

}  // namespace trackcover::sim
