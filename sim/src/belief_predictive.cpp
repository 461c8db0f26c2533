// PredictiveCoverage: the beliefs' weighted particles flown forward under their own future
// maneuvers and deposited on the grid at each time, as a FastCoverage (docs/belief.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "coverage/box.hpp"
#include "coverage/disk.hpp"
#include "coverage/fast_data.hpp"
#include "coverage/marginal.hpp"
#include "coverage/parallel_indices.hpp"
#include "coverage/spline.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_belief.hpp"

namespace trackcover::sim {
namespace {

// One belief's particles as straight segments: segment s runs from `start[s]` (the belief's
// time, then the maneuvering times after it) at a constant velocity, particle-major arrays.
struct FlightPlan {
  const TargetModel* model = nullptr;
  int first_interval = 0;  // the interval the belief is in
  int particles = 0;
  std::vector<double> start;            // per segment
  std::vector<Eigen::Vector2d> origin;  // [s * particles + p]
  std::vector<Eigen::Vector2d> velocity;
  std::vector<double> weight;  // per particle
  // With planned looks, the weight each particle deposits at time k: [k * particles + p].
  std::vector<double> deposited;

  Eigen::Vector2d PositionAt(int s, int p, double t) const {
    const std::size_t i = static_cast<std::size_t>(s) * particles + p;
    return origin[i] + (t - start[s]) * velocity[i];
  }
  double DepositedWeight(int k, int p) const {
    return deposited.empty() ? weight[p] : deposited[static_cast<std::size_t>(k) * particles + p];
  }
};

Eigen::Vector2d Velocity(double heading, double speed) {
  return speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
}

// The future maneuvers: for each particle in turn, heading then speed of every interval after
// the current one, a fixed number of draws whatever times are asked for.
FlightPlan PlanFlights(const TargetBelief& belief, std::mt19937_64 rng) {
  FlightPlan plan;
  const TargetModel& model = belief.Model();
  plan.model = &model;
  const std::span<const Particle> particles = belief.Particles();
  const int n = static_cast<int>(particles.size());
  const int m = static_cast<int>(model.intervals.size());
  plan.first_interval = model.IntervalAt(belief.Time());
  plan.particles = n;
  const int segments = m - plan.first_interval;
  plan.start.push_back(belief.Time());
  for (int s = 1; s < segments; ++s)
    plan.start.push_back(model.intervals[plan.first_interval + s].start);
  plan.origin.resize(static_cast<std::size_t>(segments) * n);
  plan.velocity.resize(plan.origin.size());
  plan.weight.resize(n);
  for (int p = 0; p < n; ++p) {
    const Particle& particle = particles[p];
    plan.weight[p] = particle.weight;
    Eigen::Vector2d x = particle.position;
    Eigen::Vector2d v = Velocity(particle.heading, particle.speed);
    for (int s = 0; s < segments; ++s) {
      const std::size_t i = static_cast<std::size_t>(s) * n + p;
      if (s > 0) {
        const ManeuverInterval& in = model.intervals[plan.first_interval + s];
        const double heading = in.heading.Sample(rng);
        const double speed = in.speed.Sample(rng);
        v = Velocity(heading, speed);
      }
      plan.origin[i] = x;
      plan.velocity[i] = v;
      if (s + 1 < segments) x += (plan.start[s + 1] - plan.start[s]) * v;
    }
  }
  return plan;
}

// FlightPlan::deposited: each particle's weight at time k times the probability that no look
// before k saw it (1 - detection_probability for every look whose disk held it).
void DiscountByLooks(FlightPlan& plan, const std::vector<double>& times,
                     std::span<const std::vector<Look>> looks) {
  plan.deposited.resize(times.size() * static_cast<std::size_t>(plan.particles));
  std::vector<double> unseen = plan.weight;
  for (std::size_t k = 0; k < times.size(); ++k) {
    std::copy(unseen.begin(), unseen.end(), plan.deposited.begin() + k * plan.particles);
    if (looks[k].empty()) continue;
    // Past Tf particles stand still, as the world's targets do (and as Depositor::At has them).
    const double tc = std::min(times[k], plan.model->intervals.back().end);
    const int s = plan.model->IntervalAt(tc) - plan.first_interval;
    for (int p = 0; p < plan.particles; ++p) {
      if (!(unseen[p] > 0.0)) continue;
      const Eigen::Vector2d x = plan.PositionAt(s, p, tc);
      for (const Look& look : looks[k]) {
        if ((x - look.position).squaredNorm() <= look.radius * look.radius) {
          unseen[p] *= 1.0 - look.detection_probability;
        }
      }
    }
  }
}

void CheckPlannedLooks(const std::vector<double>& times,
                       std::span<const std::vector<Look>> planned_looks) {
  if (planned_looks.size() != times.size()) {
    throw std::invalid_argument("PredictiveCoverage: " + std::to_string(planned_looks.size()) +
                                " lists of planned looks for " + std::to_string(times.size()) +
                                " times");
  }
  if (!std::is_sorted(times.begin(), times.end())) {
    throw std::invalid_argument("PredictiveCoverage: planned looks need increasing times");
  }
}

// The weighted particles of every plan at time t, each spread over its 4 x 4 nearest nodes by
// the cubic B-spline weights (they sum to 1, so the deposit keeps the mass), as a density.
class Depositor {
 public:
  explicit Depositor(const GridGeometry& grid) : grid_(grid) {}

  // The density (1/m^2) at the nodes of a box around the particles' footprints, in a buffer
  // reused from one time to the next (fresh boxes would cost page faults every time).
  // Time index `time` of the plans' deposited weights is t.
  const coverage_detail::Box<double>& At(const std::vector<FlightPlan>& plans, int time, double t) {
    u_.clear();
    v_.clear();
    w_.clear();
    int x0 = grid_.nx, y0 = grid_.ny, x1 = 0, y1 = 0;
    const double inv_h = 1.0 / grid_.cell;
    for (const FlightPlan& plan : plans) {
      const TargetModel& model = *plan.model;
      const double tc = std::min(t, model.intervals.back().end);
      const int s = model.IntervalAt(tc) - plan.first_interval;
      for (int p = 0; p < plan.particles; ++p) {
        const double weight = plan.DepositedWeight(time, p);
        if (!(weight > 0.0)) continue;
        const Eigen::Vector2d x = plan.PositionAt(s, p, tc);
        const double u = coverage_detail::IndexInRange((x.x() - grid_.x0) * inv_h, 0, grid_.nx);
        const double v = coverage_detail::IndexInRange((x.y() - grid_.y0) * inv_h, 0, grid_.ny);
        const int iu = coverage_detail::FloorToInt(u);
        const int iv = coverage_detail::FloorToInt(v);
        // Taps iu - 1 .. iu + 2: a particle whose taps all miss the grid has left it.
        if (iu + 2 < 0 || iu - 1 >= grid_.nx || iv + 2 < 0 || iv - 1 >= grid_.ny) continue;
        x0 = std::min(x0, iu - 1);
        y0 = std::min(y0, iv - 1);
        x1 = std::max(x1, iu + 3);
        y1 = std::max(y1, iv + 3);
        u_.push_back(u);
        v_.push_back(v);
        w_.push_back(weight);
      }
    }
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, grid_.nx);
    y1 = std::min(y1, grid_.ny);
    coverage_detail::Box<double>& box = box_;
    box.Reset(x0, y0, x1 - x0, y1 - y0);
    const double inv_area = 1.0 / grid_.CellArea();
    for (std::size_t k = 0; k < w_.size(); ++k) {
      const int iu = coverage_detail::FloorToInt(u_[k]);
      const int iv = coverage_detail::FloorToInt(v_[k]);
      double wx[4], wy[4];
      coverage_detail::CubicWeights(u_[k] - iu, wx);
      coverage_detail::CubicWeights(v_[k] - iv, wy);
      const double w = w_[k] * inv_area;
      const bool inside = iu - 1 >= x0 && iu + 2 < x1 && iv - 1 >= y0 && iv + 2 < y1;
      for (int b = 0; b < 4; ++b) {
        const int iy = iv - 1 + b;
        if (!inside && (iy < y0 || iy >= y1)) continue;
        double* row = box.Row(iy);
        const double wb = w * wy[b];
        for (int a = 0; a < 4; ++a) {
          const int ix = iu - 1 + a;
          if (!inside && (ix < x0 || ix >= x1)) continue;
          row[ix - x0] += wb * wx[a];
        }
      }
    }
    return box;
  }

 private:
  GridGeometry grid_;
  coverage_detail::Box<double> box_;
  std::vector<double> u_, v_, w_;  // scratch: the particles on the grid at this time
};

}  // namespace

FastCoverage PredictiveCoverage(std::span<const TargetBelief> beliefs, const GridGeometry& grid,
                                std::vector<double> times, std::uint64_t seed, int threads) {
  return PredictiveCoverage(beliefs, grid, std::move(times), seed, threads, {});
}

FastCoverage PredictiveCoverage(std::span<const TargetBelief> beliefs, const GridGeometry& grid,
                                std::vector<double> times, std::uint64_t seed, int threads,
                                std::span<const std::vector<Look>> planned_looks) {
  if (!planned_looks.empty()) CheckPlannedLooks(times, planned_looks);
  if (!(grid.cell > 0.0) || grid.nx < 1 || grid.ny < 1) {
    throw std::invalid_argument("PredictiveCoverage: the grid is empty");
  }
  for (const TargetBelief& b : beliefs) {
    if (b.Time() != beliefs.front().Time()) {
      throw std::invalid_argument("PredictiveCoverage: the beliefs are at different times");
    }
    const double tf = b.Model().intervals.back().end;
    // The slack of coverage_detail::LocateTime: times built as t0 + k dt may pass Tf by ulps.
    const double slack = 1e-9 * std::max(1.0, std::abs(tf - b.Model().intervals.front().start));
    for (double t : times) {
      if (!(t >= b.Time() && t <= tf + slack)) {
        throw std::invalid_argument("PredictiveCoverage: time " + std::to_string(t) +
                                    " is outside [" + std::to_string(b.Time()) + ", " +
                                    std::to_string(tf) + "]");
      }
    }
  }
  std::vector<FlightPlan> plans;
  plans.reserve(beliefs.size());
  for (std::size_t b = 0; b < beliefs.size(); ++b) {
    plans.push_back(PlanFlights(beliefs[b], MakeStream(seed, kStreamBeliefPredictive, b)));
    if (!planned_looks.empty()) DiscountByLooks(plans.back(), times, planned_looks);
  }
  const auto start = std::chrono::steady_clock::now();
  auto data = std::make_shared<FastCoverage::Data>();
  data->grid = grid;
  data->times = std::move(times);
  data->pd_bound = std::max(1.0, static_cast<double>(beliefs.size()));
  data->marginals.resize(data->times.size());
  // Stored as the prior's marginals are (FastCoverage's constructor): sharpened for the disk
  // edge, float. The box is already the particles' footprint, so there is nothing to trim.
  coverage_detail::ForEachIndexInParallel(static_cast<int>(data->times.size()), threads, [&] {
    return [&, depositor = Depositor(grid)](int k) mutable {
      const coverage_detail::Box<double>& box = depositor.At(plans, k, data->times[k]);
      data->marginals[k] = coverage_detail::SharpenedForDisk(box, coverage_detail::Extent(box),
                                                             coverage_detail::kNegligibleMarginal);
    };
  });
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return coverage_detail::FastCoverageAccess::Make(std::move(data));
}

}  // namespace trackcover::sim
