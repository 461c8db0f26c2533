// CoverageModel: grid choice, the belief chain, and the time-marginal densities of X(t).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "coverage/belief_build.hpp"
#include "coverage/impl.hpp"
#include "coverage/marginal.hpp"
#include "coverage/spline.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::sim {
namespace {

// Relative absolute sum of spline coefficients the fast path may drop at box borders.
constexpr double kFastCoefBudget = 1e-10;

}  // namespace

CoverageSettings CoverageSettings::FromScenario(const Scenario& scenario) {
  CoverageSettings s;
  double r_min = 0.0;
  double r_max = 0.0;
  for (const SensorSpec& sensor : scenario.sensors) {
    r_min = r_min == 0.0 ? sensor.fov_radius : std::min(r_min, sensor.fov_radius);
    r_max = std::max(r_max, sensor.fov_radius);
  }
  // Five cells per radius keep the fast path's 2.4-cell disk edge well inside the disk;
  // three per standard deviation keep the spline interpolation of f_X1 at ~1e-4.
  // Every group shares the grid: the narrowest start sets it.
  double sigma_min = std::numeric_limits<double>::infinity();
  for (const TargetGroup& group : scenario.targets) {
    sigma_min = std::min(sigma_min, coverage_detail::SigmaMin(group.model));
  }
  const double by_sigma = sigma_min / 3.0;
  s.cell_size = r_min > 0.0 ? std::min(r_min / 5.0, by_sigma) : by_sigma;
  s.margin =
      std::max(4.0 * r_max, 0.1 * std::max(scenario.region.Width(), scenario.region.Height()));
  if (scenario.coverage.cell_size) s.cell_size = *scenario.coverage.cell_size;
  if (scenario.coverage.margin) s.margin = *scenario.coverage.margin;
  return s;
}

CoverageModel CoverageModel::Build(const Scenario& scenario, int group) {
  if (group < 0 || group >= static_cast<int>(scenario.targets.size())) {
    throw std::out_of_range("coverage: the scenario has no target group " + std::to_string(group));
  }
  return Build(scenario.targets[group].model, scenario.region,
               CoverageSettings::FromScenario(scenario));
}

CoverageModel CoverageModel::Build(const TargetModel& target, const Region& region,
                                   const CoverageSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  if (!(settings.cell_size > 0.0) || !(settings.margin >= 0.0)) {
    throw std::invalid_argument("coverage: cell size must be positive and margin non-negative");
  }
  coverage_detail::CheckTargetModel(target);
  auto impl = std::make_shared<Impl>();
  impl->target = target;
  impl->region = region;
  impl->settings = settings;
  GridGeometry& g = impl->grid;
  g.cell = settings.cell_size;
  g.x0 = region.x_min - settings.margin;
  g.y0 = region.y_min - settings.margin;
  const Eigen::Vector2d nodes = coverage_detail::BeliefGridNodes(region, settings);
  // Scenarios are checked with their key's location at load (resources.hpp); this guards
  // direct callers.
  if (!(nodes.prod() <= limits::kMaxGridNodes)) {
    throw std::invalid_argument("coverage: grid of " + DescribeCount(nodes.x()) + " x " +
                                DescribeCount(nodes.y()) + " nodes is too large; raise cell_size");
  }
  g.nx = static_cast<int>(nodes.x());
  g.ny = static_cast<int>(nodes.y());

  coverage_detail::BeliefChain chain = coverage_detail::BuildBeliefChain(target, g);
  impl->mass = chain.mass;
  impl->coef = std::move(chain.coef);
  for (auto& values : chain.values) {
    impl->beliefs.push_back(coverage_detail::ToDensityGrid(g, std::move(values)));
  }

  const double sigma = coverage_detail::SigmaMin(target);
  impl->exact_node_spacing = settings.exact_node_spacing > 0.0 ? settings.exact_node_spacing
                                                               : std::max(g.cell, 0.7 * sigma);
  impl->coarsening = settings.fast_coarsening > 0 ? std::min(settings.fast_coarsening, 2)
                     : sigma >= 3.0 * g.cell      ? 2
                                                  : 1;
  for (std::size_t j = 0; j < impl->beliefs.size(); ++j) {
    // The fast path tolerates ~1e-7 relative: coefficients are trimmed harder and kept as float.
    const coverage_detail::Box<double> coef =
        impl->coarsening == 1
            ? coverage_detail::TrimmedPrefilter(coverage_detail::ToBox(impl->beliefs[j]), 12,
                                                kFastCoefBudget)
            : coverage_detail::TrimmedPrefilter(
                  coverage_detail::DecimateTwice(coverage_detail::ToBox(impl->beliefs[j])), 12,
                  kFastCoefBudget);
    impl->coarse_coef.push_back(coverage_detail::CastBox<float>(coef));
  }
  impl->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return CoverageModel(std::move(impl));
}

const TargetModel& CoverageModel::Target() const {
  return impl_->target;
}
const CoverageSettings& CoverageModel::Settings() const {
  return impl_->settings;
}
const GridGeometry& CoverageModel::Grid() const {
  return impl_->grid;
}
int CoverageModel::NumIntervals() const {
  return static_cast<int>(impl_->beliefs.size());
}
const DensityGrid& CoverageModel::Belief(int j) const {
  return impl_->beliefs.at(j);
}
const std::vector<BeliefMass>& CoverageModel::MassReport() const {
  return impl_->mass;
}
double CoverageModel::PrecomputeSeconds() const {
  return impl_->precompute_seconds;
}

DensityGrid CoverageModel::MarginalDensity(double t) const {
  coverage_detail::MarginalBuilder builder(*impl_);
  const coverage_detail::Rect r = builder.Compute(t);
  return coverage_detail::ToDensityGrid(
      impl_->grid, coverage_detail::SubBox(builder.Values(), r.x0, r.y0, r.x1, r.y1));
}

namespace coverage_detail {

Eigen::Vector2d BeliefGridNodes(const Region& region, const CoverageSettings& settings) {
  return {std::ceil((region.Width() + 2.0 * settings.margin) / settings.cell_size) + 1.0,
          std::ceil((region.Height() + 2.0 * settings.margin) / settings.cell_size) + 1.0};
}

IntervalTime LocateTime(const TargetModel& target, double t) {
  const double t0 = target.intervals.front().start;
  const double tf = target.intervals.back().end;
  // A few ulps of slack so that times built as t0 + k dt at the horizon's end are accepted.
  const double slack = 1e-9 * std::max(1.0, std::abs(tf - t0));
  if (!(t >= t0 - slack && t <= tf + slack)) {
    throw std::out_of_range("coverage: time " + std::to_string(t) + " is outside [" +
                            std::to_string(t0) + ", " + std::to_string(tf) + "]");
  }
  t = std::clamp(t, t0, tf);
  const int j = target.IntervalAt(t);
  return {j, std::clamp(t - target.intervals[j].start, 0.0, target.intervals[j].Duration())};
}

DensityGrid ToDensityGrid(const GridGeometry& grid, Box<double> box) {
  DensityGrid d;
  d.grid = grid;
  d.ix0 = box.ix0;
  d.iy0 = box.iy0;
  d.nx = box.nx;
  d.ny = box.ny;
  d.values = std::move(box.v);
  return d;
}

Box<double> ToBox(const DensityGrid& density) {
  Box<double> b;
  b.ix0 = density.ix0;
  b.iy0 = density.iy0;
  b.nx = density.nx;
  b.ny = density.ny;
  b.v = density.values;
  return b;
}

}  // namespace coverage_detail
}  // namespace trackcover::sim
