// Upper-bound memory and work estimates from a scenario's sizes, and the checks that refuse
// what would not fit (resources.hpp; formulas in docs/hardening.md).
#include "trackcover/sim/resources.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <thread>

#include "coverage/belief_build.hpp"
#include "coverage/impl.hpp"
#include "coverage/kernel.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/vehicle.hpp"

namespace trackcover::sim {
namespace {

// Bytes per belief-grid node of each kind of box (the boxes are trimmed to the target's
// reach, so only reachable nodes count): a belief's values and spline coefficients (double)
// and its fast-path coefficients (float); a marginal builder's buffers (kernel, convolution,
// prefilter, two upsampling stages, values: at most six doubles); a stored marginal (float).
constexpr double kBeliefBytesPerNode = 8 + 8 + 4;
constexpr double kScratchBytesPerNode = 6 * 8;
constexpr double kMarginalBytesPerNode = 4;
constexpr double kMarginalOverheadBytes = 64;  // the box header of one stored marginal
// Nodes added to a box side for the spline prefilter's padding (20 per side) and trim borders.
constexpr double kBoxPadNodes = 48;
// Per vehicle and step of a mission record: the state (VectorXd header 16 B, heap 8 nx B plus
// ~16 B of allocator overhead), the control (16 B) and two CSV rows (~64 B each).
constexpr double kVehicleStepBytes = 16 + 16 + 16 + 2 * 64;
constexpr double kStateBytesPerDim = 8;
// Per target and step: the position (16 B) and a target.csv row (~64 B).
constexpr double kTargetStepBytes = 16 + 64;
constexpr double kBox2dBodyBytes = 1024;
// Above this many times the marginal table is estimated from this many evenly spaced samples.
constexpr int kMarginalSamples = 100000;
// Per fine-grid node of one marginal, the work besides the convolution: trimming, the coarse
// grid's prefilter and two upsampling stages, and the disk sharpening (a few passes each).
constexpr double kMarginalWorkPerNode = 32;
// Multiply-adds of the coverage precomputation per second and core, measured here (the
// belief chain and the marginals 4-5e9, the P_d fields 3e9 per unit of EstimateWork).
constexpr double kCoverageWorkPerSecond = 4e9;

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

// Whether the heading arc [lo, hi] holds `angle` modulo 2 pi.
bool ArcContains(double lo, double hi, double angle) {
  const double turn = 2.0 * std::numbers::pi;
  return angle + turn * std::ceil((lo - angle) / turn) <= hi;
}

// [min, max] of v cos(theta) (x) or v sin(theta) over the interval's heading and speed
// supports; v >= 0, so each bound is at an end of the speed support.
Range VelocityRange(const ManeuverInterval& in, bool x) {
  const auto f = [x](double a) { return x ? std::cos(a) : std::sin(a); };
  const double lo = in.heading.low;
  const double hi = in.heading.high;
  double f_min = std::min(f(lo), f(hi));
  double f_max = std::max(f(lo), f(hi));
  const double peak = x ? 0.0 : 0.5 * std::numbers::pi;  // where f = 1
  if (ArcContains(lo, hi, peak)) f_max = 1.0;
  if (ArcContains(lo, hi, peak + std::numbers::pi)) f_min = -1.0;
  const double v_lo = in.speed.low;
  const double v_hi = in.speed.high;
  return {f_min >= 0.0 ? v_lo * f_min : v_hi * f_min, f_max >= 0.0 ? v_hi * f_max : v_lo * f_max};
}

struct Extent {
  Range x;
  Range y;
};

// Where the target can be at time t: x1's Gaussian reach plus every displacement so far.
Extent ReachAt(const TargetModel& target, double t) {
  const Eigen::Vector2d& mu = target.initial_mean;
  const double rx = coverage_detail::kGaussianReach * std::sqrt(target.initial_covariance(0, 0));
  const double ry = coverage_detail::kGaussianReach * std::sqrt(target.initial_covariance(1, 1));
  Extent e{{mu.x() - rx, mu.x() + rx}, {mu.y() - ry, mu.y() + ry}};
  for (const ManeuverInterval& in : target.intervals) {
    const double tau = std::clamp(t - in.start, 0.0, in.Duration());
    if (!(tau > 0.0)) break;
    const Range vx = VelocityRange(in, true);
    const Range vy = VelocityRange(in, false);
    e.x = {e.x.lo + vx.lo * tau, e.x.hi + vx.hi * tau};
    e.y = {e.y.lo + vy.lo * tau, e.y.hi + vy.hi * tau};
  }
  return e;
}

// The belief grid: origin, cell and nodes per axis.
struct GridFrame {
  double x0 = 0.0;
  double y0 = 0.0;
  double cell = 1.0;
  Eigen::Vector2d nodes = Eigen::Vector2d::Zero();
};

GridFrame FrameOf(const Scenario& scenario, const CoverageSettings& settings) {
  return {scenario.region.x_min - settings.margin, scenario.region.y_min - settings.margin,
          settings.cell_size, coverage_detail::BeliefGridNodes(scenario.region, settings)};
}

// Nodes along one axis of a box over [lo, hi] clipped to the grid, padded.
double AxisNodes(const Range& r, double origin, double cell, double nodes) {
  const double a = std::max(r.lo, origin);
  const double b = std::min(r.hi, origin + (nodes - 1.0) * cell);
  if (b < a) return 0.0;  // off the grid: nothing is stored
  return std::min(nodes, (b - a) / cell + kBoxPadNodes);
}

double BoxNodes(const Extent& e, const GridFrame& g) {
  return AxisNodes(e.x, g.x0, g.cell, g.nodes.x()) * AxisNodes(e.y, g.y0, g.cell, g.nodes.y());
}

// Nodes of the displacement kernel of `tau` seconds into an interval (the whole interval by
// default), unclipped (convolutions are cropped to the grid only after they are computed).
Eigen::Vector2d KernelBox(const ManeuverInterval& in, double cell, double tau) {
  const Range vx = VelocityRange(in, true);
  const Range vy = VelocityRange(in, false);
  return {(vx.hi - vx.lo) * tau / cell + 4.0, (vy.hi - vy.lo) * tau / cell + 4.0};
}
Eigen::Vector2d KernelBox(const ManeuverInterval& in, double cell) {
  return KernelBox(in, cell, in.Duration());
}

// Multiply-adds of pushing a belief box of `box_nodes` nodes through `tau` seconds of interval
// `in` on a grid of `cell` m: ConvolveInto multiplies every coefficient with every kernel node
// of each kernel row's non-zero run (bounded by the kernel's box), and the kernel itself costs
// 16 deposits per heading x speed quadrature node.
double ConvolutionWork(double box_nodes, const ManeuverInterval& in, double tau, double cell) {
  const coverage_detail::KernelNodeCounts counts =
      coverage_detail::KernelNodeCountsFor(in.heading, in.speed, tau, 0.5 * cell);
  return box_nodes * KernelBox(in, cell, tau).prod() + 16.0 * counts.heading * counts.speed;
}

// The largest |p| of a start in the region (a model whose A acts on the position moves faster
// far from the origin).
double StartRadius(const Region& region) {
  return std::max({std::hypot(region.x_min, region.y_min), std::hypot(region.x_min, region.y_max),
                   std::hypot(region.x_max, region.y_min), std::hypot(region.x_max, region.y_max)});
}

bool SameModel(const VehicleDynamics& x, const VehicleDynamics& y) {
  return x.kind == y.kind && x.a.rows() == y.a.rows() && x.a.cols() == y.a.cols() &&
         x.b.rows() == y.b.rows() && x.b.cols() == y.b.cols() && x.a == y.a && x.b == y.b;
}

// Box2D sub-steps per world step: a sub-step moves a hull at most min(its diameter, 1 m), and a
// vehicle moves at most its model's top speed over the horizon (TopSpeedBound: sqrt 2
// max_speed, sqrt 2 max_accel (1 - e^{-c T}) / c, or the lti bound).
double SubStepsPerStep(const Scenario& scenario) {
  double translation = 0.0;
  double hull = std::numeric_limits<double>::infinity();
  const double start_radius = StartRadius(scenario.region);
  const VehicleDynamics* previous = nullptr;  // groups share a model: compute it once
  double speed = 0.0;
  for (const SensorSpec& s : scenario.sensors) {
    hull = std::min(hull, s.hull_radius);
    const VehicleDynamics& d = s.dynamics;
    if (!previous || !SameModel(*previous, d)) {
      speed = TopSpeedBound(d, scenario.tf - scenario.t0, start_radius);
      previous = &d;
    }
    translation = std::max(translation, speed * scenario.time_step);
  }
  if (scenario.sensors.empty()) return 1.0;
  return std::max(1.0, std::ceil(translation / std::min(2.0 * hull, 1.0) - 1e-9));
}

[[noreturn]] void Refuse(const Scenario& scenario, const std::string& key,
                         const std::string& message) {
  throw ScenarioError(scenario.Where(key), key, message);
}

// The key whose value sets the belief grid's cell: coverage.cell_size when given.
std::string CellKey(const Scenario& scenario) {
  return scenario.coverage.cell_size ? "coverage.cell_size" : "region";
}

std::string CellAdvice(const Scenario& scenario, const CoverageSettings& settings) {
  return scenario.coverage.cell_size
             ? "raise coverage.cell_size (now " + DescribeCount(settings.cell_size) + " m)"
             : "set coverage.cell_size above the automatic " + DescribeCount(settings.cell_size) +
                   " m (min(r_min / 5, sigma_min / 3)), or shrink the region";
}

// "about 9 min on one core" for a work estimate (limits::kMaxCoverageWork's rate).
std::string WorkTime(double work) {
  const double seconds = work / kCoverageWorkPerSecond;
  char text[64];
  if (seconds < 120.0) {
    std::snprintf(text, sizeof text, "about %.2g s on one core", seconds);
  } else if (seconds < 7200.0) {
    std::snprintf(text, sizeof text, "about %.2g min on one core", seconds / 60.0);
  } else {
    std::snprintf(text, sizeof text, "about %.2g h on one core", seconds / 3600.0);
  }
  return text;
}

}  // namespace

std::string DescribeCount(double count) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", count);
  return text;
}

std::string DescribeBytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

ResourceEstimate EstimateResources(const Scenario& scenario, double num_targets,
                                   double marginal_times) {
  ResourceEstimate r;
  const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
  const GridFrame grid = FrameOf(scenario, settings);
  r.grid_nodes = grid.nodes.prod();

  // Every group's belief chain is built (their marginals are summed): bytes and work add up.
  double largest_conv = 0.0;
  for (std::size_t g = 0; g < scenario.targets.size(); ++g) {
    const TargetModel& target = scenario.targets[g].model;
    for (std::size_t j = 0; j < target.intervals.size(); ++j) {
      const ManeuverInterval& in = target.intervals[j];
      const double belief = BoxNodes(ReachAt(target, in.start), grid);
      r.belief_bytes += kBeliefBytesPerNode * belief;
      const coverage_detail::KernelNodeCounts counts = coverage_detail::KernelNodeCountsFor(
          in.heading, in.speed, in.Duration(), 0.5 * grid.cell);
      if (counts.heading * counts.speed > r.kernel_nodes) {
        r.kernel_nodes = counts.heading * counts.speed;
        r.kernel_interval = static_cast<int>(j);
        r.kernel_group = static_cast<int>(g);
      }
      // The convolution's output spans the belief's box plus the kernel's, before cropping.
      const Eigen::Vector2d kernel = KernelBox(in, grid.cell);
      const double reach = std::max(in.speed.high, 0.0) * in.Duration() / grid.cell;
      if (!(reach <= r.reach_cells)) {  // NaN-safe: an infinite reach is kept
        r.reach_cells = reach;
        r.reach_interval = static_cast<int>(j);
        r.reach_group = static_cast<int>(g);
      }
      const double side = std::sqrt(std::max(belief, 1.0));
      largest_conv = std::max(largest_conv, (side + kernel.x()) * (side + kernel.y()));
      // Every interval but the last pushes its belief to the next one.
      if (j + 1 < target.intervals.size()) {
        r.belief_work += ConvolutionWork(belief, in, in.Duration(), grid.cell);
      }
    }
  }
  r.scratch_bytes_per_thread = kScratchBytesPerNode * largest_conv;
  r.belief_bytes += r.scratch_bytes_per_thread;

  const double n = scenario.NumSensors();
  const double steps = scenario.NumSteps();
  r.vehicle_substeps = n * steps * SubStepsPerStep(scenario);
  double state_dims = 0.0;
  for (const SensorSpec& s : scenario.sensors) state_dims += s.dynamics.StateDim();
  r.mission_bytes = (steps + 1.0) * (n * kVehicleStepBytes + kStateBytesPerDim * state_dims +
                                     num_targets * kTargetStepBytes) +
                    n * kBox2dBodyBytes;

  if (marginal_times > 0) {
    const double samples = std::min(marginal_times, static_cast<double>(kMarginalSamples));
    const double span = scenario.tf - scenario.t0;
    double sum = 0.0;
    double work = 0.0;
    for (const TargetGroup& group : scenario.targets) {
      const TargetModel& target = group.model;
      // The fast path convolves on a grid `c` times coarser (CoverageModel::Build's choice):
      // boxes and kernels have c^2 times fewer nodes each.
      const double c = coverage_detail::SigmaMin(target) >= 3.0 * grid.cell ? 2.0 : 1.0;
      for (double k = 1; k <= samples; ++k) {
        const double t = scenario.t0 + span * k / samples;
        const double nodes = BoxNodes(ReachAt(target, t), grid);
        sum += nodes;
        const int j = target.IntervalAt(t);
        const ManeuverInterval& in = target.intervals[j];
        const double tau = std::clamp(t - in.start, 0.0, in.Duration());
        const double coef_nodes = BoxNodes(ReachAt(target, in.start), grid) / (c * c);
        work += ConvolutionWork(coef_nodes, in, tau, c * grid.cell) + kMarginalWorkPerNode * nodes;
      }
    }
    // Several groups: each group's table, and their sum.
    const double tables = scenario.targets.size() > 1 ? 2.0 : 1.0;
    r.marginal_bytes =
        tables * marginal_times * (kMarginalOverheadBytes + kMarginalBytesPerNode * sum / samples);
    r.marginal_work = marginal_times * work / samples;
  }
  return r;
}

double EstimateCoverageFieldBytes(const Scenario& scenario, int num_times, double radius) {
  const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
  const GridFrame grid = FrameOf(scenario, settings);
  // CoverageField::EstimateBytes on the marginal boxes' upper bounds: each box widened by the
  // disk's reach in nodes on both sides (field.cpp's NodeReach).
  const double pad = 2.0 * (std::ceil(radius / grid.cell + 0.5 * (1.0 + std::sqrt(2.0))) + 1.0);
  const double samples =
      std::min(static_cast<double>(num_times), static_cast<double>(kMarginalSamples));
  const double span = scenario.tf - scenario.t0;
  double sum = 0.0;
  // The groups' summed marginal spans their boxes' union, at most the sum of their areas.
  for (const TargetGroup& group : scenario.targets) {
    for (double k = 1; k <= samples; ++k) {
      const Extent e = ReachAt(group.model, scenario.t0 + span * k / samples);
      const double nx = AxisNodes(e.x, grid.x0, grid.cell, grid.nodes.x());
      const double ny = AxisNodes(e.y, grid.y0, grid.cell, grid.nodes.y());
      if (nx * ny > 0.0) sum += (nx + pad) * (ny + pad);
    }
  }
  return num_times * (kMarginalOverheadBytes + 4.0 * sum / samples);
}

namespace {

// The particles of `num_targets` beliefs against limits::kMaxBeliefBytes.
void CheckBeliefBytes(const Scenario& scenario, double num_targets) {
  const double bytes = static_cast<double>(scenario.belief.particles) * num_targets *
                       limits::kBeliefBytesPerParticle;
  if (!(bytes <= limits::kMaxBeliefBytes)) {
    const bool given = scenario.locations.count("belief.particles") > 0;
    Refuse(scenario, given ? "belief.particles" : "targets",
           DescribeCount(scenario.belief.particles) + " particles x " + DescribeCount(num_targets) +
               " targets need about " + DescribeBytes(bytes) +
               " for the beliefs, more than the limit of " +
               DescribeBytes(limits::kMaxBeliefBytes) + ": use fewer particles or targets");
  }
}

}  // namespace

void CheckScenarioResources(const Scenario& scenario) {
  const double n = scenario.NumSensors();
  if (n > limits::kMaxSensors) {
    Refuse(scenario, "sensors",
           "the groups add up to " + DescribeCount(n) + " vehicles, more than the limit of " +
               DescribeCount(limits::kMaxSensors) +
               " (start placement compares every pair); use fewer or smaller groups");
  }
  const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
  const ResourceEstimate r = EstimateResources(scenario, scenario.NumTargets());
  if (!(r.grid_nodes <= limits::kMaxGridNodes)) {
    const Eigen::Vector2d nodes = coverage_detail::BeliefGridNodes(scenario.region, settings);
    // A margin given in the file is to blame when the region alone would fit.
    CoverageSettings bare = settings;
    bare.margin = 0.0;
    const double bare_nodes = coverage_detail::BeliefGridNodes(scenario.region, bare).prod();
    if (scenario.coverage.margin && bare_nodes <= limits::kMaxGridNodes) {
      Refuse(scenario, "coverage.margin",
             "a margin of " + DescribeCount(settings.margin) +
                 " m per side makes the belief grid " + DescribeCount(nodes.x()) + " x " +
                 DescribeCount(nodes.y()) + " nodes (cell " + DescribeCount(settings.cell_size) +
                 " m), more than the limit of " + DescribeCount(limits::kMaxGridNodes) +
                 ": lower coverage.margin (the region alone needs " + DescribeCount(bare_nodes) +
                 " nodes)");
    }
    Refuse(scenario, CellKey(scenario),
           "the belief grid would have " + DescribeCount(nodes.x()) + " x " +
               DescribeCount(nodes.y()) + " nodes (region plus a margin of " +
               DescribeCount(settings.margin) + " m per side, cell " +
               DescribeCount(settings.cell_size) + " m), more than the limit of " +
               DescribeCount(limits::kMaxGridNodes) + ": " + CellAdvice(scenario, settings) +
               ", or lower coverage.margin");
  }
  for (const TargetGroup& group : scenario.targets) {
    const double sigma_min = coverage_detail::SigmaMin(group.model);
    if (!(1.5 * settings.cell_size / sigma_min <= limits::kMaxGaussianSubsamples)) {
      Refuse(scenario, group.key_path + ".initial_position.covariance",
             "its smallest standard deviation, " + DescribeCount(sigma_min) + " m, is below " +
                 DescribeCount(1.5 / limits::kMaxGaussianSubsamples) + " of the belief cell (" +
                 DescribeCount(settings.cell_size) +
                 " m), which cell-averaging cannot resolve: widen the covariance or lower "
                 "coverage.cell_size");
    }
  }
  const auto interval_key = [&](int group, int interval) {
    return scenario.targets[group].key_path + ".intervals[" + std::to_string(interval) + "]";
  };
  if (!(r.reach_cells <= limits::kMaxReachCells)) {
    Refuse(scenario, interval_key(r.reach_group, r.reach_interval),
           "the target may move " + DescribeCount(r.reach_cells * settings.cell_size) +
               " m in this interval, " + DescribeCount(r.reach_cells) + " grid cells of " +
               DescribeCount(settings.cell_size) + " m, more than the limit of " +
               DescribeCount(limits::kMaxReachCells) + ": lower its top speed or shorten it");
  }
  if (!(r.kernel_nodes <= limits::kMaxKernelNodes)) {
    Refuse(scenario, interval_key(r.kernel_group, r.kernel_interval),
           "the target's displacement over this interval spans " + DescribeCount(r.kernel_nodes) +
               " quadrature nodes at cell " + DescribeCount(settings.cell_size) +
               " m, more than the limit of " + DescribeCount(limits::kMaxKernelNodes) +
               ": narrow its speed or heading support, shorten it, or " +
               CellAdvice(scenario, settings));
  }
  if (!(r.belief_work <= limits::kMaxCoverageWork)) {
    Refuse(scenario, CellKey(scenario),
           "the target beliefs take about " + DescribeCount(r.belief_work) +
               " multiply-adds to precompute, more than the limit of " +
               DescribeCount(limits::kMaxCoverageWork) + " (" + WorkTime(r.belief_work) +
               "): " + CellAdvice(scenario, settings));
  }
  if (!(r.belief_bytes <= limits::kMemoryBytes)) {
    Refuse(scenario, CellKey(scenario),
           "the target beliefs need about " + DescribeBytes(r.belief_bytes) +
               ", more than the limit of " + DescribeBytes(limits::kMemoryBytes) + ": " +
               CellAdvice(scenario, settings));
  }
  if (!(r.vehicle_substeps <= limits::kMaxVehicleSubSteps)) {
    Refuse(scenario, "time_step",
           DescribeCount(n) + " vehicles x " + std::to_string(scenario.NumSteps()) + " steps x " +
               DescribeCount(r.vehicle_substeps / std::max(1.0, n * scenario.NumSteps())) +
               " Box2D sub-steps per step = " + DescribeCount(r.vehicle_substeps) +
               " vehicle sub-steps, more than the limit of " +
               DescribeCount(limits::kMaxVehicleSubSteps) +
               " (hours of simulation): use a longer time_step, fewer vehicles, or larger hulls "
               "(a sub-step moves a hull at most its diameter)");
  }
  CheckBeliefBytes(scenario, scenario.NumTargets());
  if (!(r.mission_bytes + r.belief_bytes <= limits::kMemoryBytes)) {
    Refuse(scenario, "time_step",
           "a mission record of " + std::to_string(scenario.NumSteps()) + " steps x " +
               DescribeCount(n) + " vehicles needs about " + DescribeBytes(r.mission_bytes) +
               ", more than the limit of " + DescribeBytes(limits::kMemoryBytes) +
               ": use a longer time_step or fewer vehicles");
  }
}

void CheckBeliefResources(const Scenario& scenario, double num_targets) {
  CheckBeliefBytes(scenario, num_targets);
  const double work = static_cast<double>(scenario.belief.particles) * num_targets *
                      scenario.NumSensors() * scenario.NumSteps();
  if (!(work <= limits::kMaxBeliefWork)) {
    const bool given = scenario.locations.count("belief.particles") > 0;
    Refuse(scenario, given ? "belief.particles" : "sensors",
           "the beliefs of " + DescribeCount(num_targets) + " targets x " +
               DescribeCount(scenario.belief.particles) + " particles, tested against " +
               std::to_string(scenario.NumSensors()) + " looks at each of " +
               std::to_string(scenario.NumSteps()) + " steps, take " + DescribeCount(work) +
               " evaluations, more than the limit of " + DescribeCount(limits::kMaxBeliefWork) +
               ": use fewer particles (belief.particles), targets, sensors or steps");
  }
}

void CheckMarginalTable(const Scenario& scenario, int num_times, int threads,
                        const std::string& threads_option) {
  const ResourceEstimate r = EstimateResources(scenario, 1, num_times);
  const double work = r.belief_work + r.marginal_work;
  if (!(work <= limits::kMaxCoverageWork)) {
    const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
    const bool world_steps = num_times == scenario.NumSteps();
    Refuse(scenario, world_steps ? "time_step" : CellKey(scenario),
           "the target pdf precomputed at " + std::to_string(num_times) + " times takes about " +
               DescribeCount(work) + " multiply-adds, more than the limit of " +
               DescribeCount(limits::kMaxCoverageWork) + " (" + WorkTime(work) + "): " +
               (world_steps ? "use a longer time_step (fewer steps), or "
                            : "use fewer planner steps, or ") +
               CellAdvice(scenario, settings));
  }
  const double workers =
      threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());  // 0: all cores
  const double one_thread = r.marginal_bytes + r.belief_bytes;
  const double bytes = one_thread + (workers - 1) * r.scratch_bytes_per_thread;
  if (!(bytes <= limits::kMemoryBytes) && one_thread <= limits::kMemoryBytes) {
    // The threads' scratch buffers are what does not fit: the option is to blame.
    const double most = std::floor((limits::kMemoryBytes - one_thread) /
                                   std::max(r.scratch_bytes_per_thread, 1.0)) +
                        1.0;
    const std::string count = std::to_string(static_cast<long long>(workers));
    throw InputError(threads_option + " " + std::to_string(threads) +
                     (threads > 0 ? "" : " (all " + count + " cores)") +
                     ": the target pdf precomputed at " + std::to_string(num_times) + " times on " +
                     count + " threads needs about " + DescribeBytes(bytes) +
                     " (one thread's buffers: " + DescribeBytes(r.scratch_bytes_per_thread) +
                     "), more than the limit of " + DescribeBytes(limits::kMemoryBytes) +
                     ": use at most " + std::to_string(static_cast<long long>(most)) + " threads");
  }
  if (!(bytes <= limits::kMemoryBytes)) {
    const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
    const bool world_steps = num_times == scenario.NumSteps();
    Refuse(scenario, world_steps ? "time_step" : CellKey(scenario),
           "the target pdf precomputed at " + std::to_string(num_times) + " times needs about " +
               DescribeBytes(bytes) + ", more than the limit of " +
               DescribeBytes(limits::kMemoryBytes) + ": " +
               (world_steps ? "use a longer time_step (fewer steps), or " : "") +
               CellAdvice(scenario, settings));
  }
}

void CheckCoverageField(const Scenario& scenario, int num_times, double field_bytes,
                        double field_work) {
  const ResourceEstimate r = EstimateResources(scenario, 1, num_times);
  const double work = r.belief_work + r.marginal_work + field_work;
  if (!(work <= limits::kMaxCoverageWork)) {
    const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
    Refuse(scenario, CellKey(scenario),
           "the planners' P_d fields at " + std::to_string(num_times) + " times take about " +
               DescribeCount(field_work) + " multiply-adds beside the target pdf's " +
               DescribeCount(r.belief_work + r.marginal_work) + ", more than the limit of " +
               DescribeCount(limits::kMaxCoverageWork) + " in all (" + WorkTime(work) +
               "): use fewer planner steps, or " + CellAdvice(scenario, settings));
  }
  const double bytes = r.marginal_bytes + r.belief_bytes + field_bytes;
  if (!(bytes <= limits::kMemoryBytes)) {
    const CoverageSettings settings = CoverageSettings::FromScenario(scenario);
    Refuse(scenario, CellKey(scenario),
           "the planners' P_d fields at " + std::to_string(num_times) + " times need about " +
               DescribeBytes(field_bytes) + " beside the target pdf's " +
               DescribeBytes(r.marginal_bytes + r.belief_bytes) + ", more than the limit of " +
               DescribeBytes(limits::kMemoryBytes) + " in all: use fewer planner steps, or " +
               CellAdvice(scenario, settings));
  }
}

}  // namespace trackcover::sim
