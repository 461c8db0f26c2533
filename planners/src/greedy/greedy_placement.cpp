#include "greedy/greedy_placement.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace trackcover::planners {
namespace {

// Arrival means within this fraction of the smallest FoV radius of the site.
constexpr double kArrivalTolerance = 0.2;
constexpr int kMaxRefineEvaluations = 400;
// Arrival tables span +-(region size) with this many intervals per half-axis (9.4 m on
// paper_fig5, where interpolating the single integrator's arrival costs under 0.5 s).
constexpr double kArrivalIntervals = 64.0;

bool SameDynamics(const sim::VehicleDynamics& a, const sim::VehicleDynamics& b) {
  return a.a.rows() == b.a.rows() && a.a == b.a && a.b == b.b;
}

}  // namespace

GreedyPrecomputation::GreedyPrecomputation(const sim::FastCoverage& world_steps,
                                           const sim::Scenario& scenario,
                                           const GreedyOptions& options)
    : coverage_(world_steps),
      options_(options),
      region_(scenario.region),
      time_step_(scenario.time_step),
      steps_(world_steps.NumTimes()) {
  stride_ = std::max(1, static_cast<int>(std::lround(kGreedyBlockSeconds / time_step_)));
  PlaceCandidates(options.grid_spacing);
  double min_fov = std::numeric_limits<double>::infinity();
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    if (std::find(radii_.begin(), radii_.end(), sensor.fov_radius) == radii_.end()) {
      radii_.push_back(sensor.fov_radius);
    }
    min_fov = std::min(min_fov, sensor.fov_radius);
  }
  ValueColumns();

  auto tables = std::make_shared<std::vector<ArrivalTable>>();
  if (options.value == GreedyValue::kArrival) {
    const Eigen::Vector2d extent(region_.Width(), region_.Height());
    const double spacing = extent.maxCoeff() / kArrivalIntervals;
    for (const sim::SensorSpec& sensor : scenario.sensors) {
      const bool known = std::any_of(dynamics_.begin(), dynamics_.end(), [&](const auto& d) {
        return SameDynamics(d, sensor.dynamics);
      });
      if (known) continue;
      dynamics_.push_back(sensor.dynamics);
      tables->emplace_back(sim::Discretize(sensor.dynamics, time_step_), options.control_weight,
                           extent, spacing, kArrivalTolerance * min_fov, steps_);
    }
  }
  tables_ = std::move(tables);
}

void GreedyPrecomputation::PlaceCandidates(double h) {
  candidates_.clear();
  for (double y = region_.y_min + 0.5 * h; y < region_.y_max; y += h) {
    for (double x = region_.x_min + 0.5 * h; x < region_.x_max; x += h) {
      candidates_.emplace_back(x, y);
    }
  }
  candidate_columns_ = 0;
  for (double x = region_.x_min + 0.5 * h; x < region_.x_max; x += h) ++candidate_columns_;
  candidate_spacing_ = h;
}

GreedyPrecomputation GreedyPrecomputation::Revalued(const sim::FastCoverage& coverage,
                                                    int steps_per_time, double grid_spacing) const {
  GreedyPrecomputation revalued = *this;
  revalued.PlaceCandidates(grid_spacing);
  revalued.coverage_ = coverage;
  revalued.steps_ = coverage.NumTimes();
  revalued.steps_per_time_ = steps_per_time;
  revalued.stride_ = std::max(
      1, static_cast<int>(std::lround(kGreedyBlockSeconds / (time_step_ * steps_per_time))));
  revalued.options_.threads = 1;  // a re-plan runs inside its mission's thread
  revalued.ValueColumns();
  return revalued;
}

void GreedyPrecomputation::ValueColumns() {
  // Columns: one independent task per candidate, so any thread count gives the same numbers.
  const int blocks = (steps_ + stride_ - 1) / stride_;
  auto values = std::make_shared<Values>();
  values->columns.assign(radii_.size(), std::vector<Column>(candidates_.size()));
  // Where each block's marginal can give a disk of radius r any P_d: its box widened by r and
  // the disk's edge (stencil reach, as CoverageField's tables). Elsewhere P_d is exactly 0, so
  // skipping those candidates changes no value (most of them, on a re-plan's predictive).
  std::vector<Eigen::AlignedBox2d> mass(blocks);
  double cell = 0.0;
  for (int b = 0; b < blocks; ++b) {
    const int begin = b * stride_;
    const sim::DensityGrid density =
        coverage_.Density(begin + std::min(stride_, steps_ - begin) / 2);
    if (density.nx == 0 || density.ny == 0) continue;
    const sim::GridGeometry& g = density.grid;
    cell = g.cell;
    mass[b].extend(g.Node(density.ix0, density.iy0));
    mass[b].extend(g.Node(density.ix0 + density.nx - 1, density.iy0 + density.ny - 1));
  }
  const double edge = (2.0 + 0.5 * (1.0 + std::sqrt(2.0))) * cell;
  auto fill = [&](int worker, int workers) {
    std::vector<double> sample(blocks);
    for (std::size_t ri = 0; ri < radii_.size(); ++ri) {
      const double reach = radii_[ri] + edge;
      for (std::size_t c = worker; c < candidates_.size(); c += workers) {
        int first = blocks;
        for (int b = 0; b < blocks; ++b) {
          const int begin = b * stride_;  // 0-based coverage index of the block's first step
          const int length = std::min(stride_, steps_ - begin);
          if (mass[b].isEmpty() || mass[b].exteriorDistance(candidates_[c]) > reach) {
            sample[b] = 0.0;
            continue;
          }
          sample[b] = length * steps_per_time_ *
                      coverage_.Pd(begin + length / 2, candidates_[c], radii_[ri]);
          if (sample[b] > 0.0 && first == blocks) first = b;
        }
        Column& column = values->columns[ri][c];
        column.first_block = first;
        column.tail.assign(blocks - first + 1, 0.0);
        for (int b = blocks - 1; b >= first; --b) {
          column.tail[b - first] = column.tail[b - first + 1] + sample[b];
        }
      }
    }
  };
  const int workers = std::max(1, options_.threads);
  if (workers == 1) {
    fill(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(fill, w, workers);
    for (std::thread& t : pool) t.join();
  }
  for (const std::vector<Column>& columns : values->columns) {
    std::vector<double>& totals = values->totals.emplace_back();
    for (const Column& column : columns) totals.push_back(column.tail.front());
    std::vector<int>& order = values->by_total.emplace_back(totals.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return totals[a] > totals[b]; });
  }
  values_ = std::move(values);
}

int GreedyPrecomputation::TimeIndex(int first_step) const {
  return (std::max(first_step, 1) + steps_per_time_ - 1) / steps_per_time_ - 1;
}

GreedyPrecomputation::Kind GreedyPrecomputation::KindOf(const sim::SensorSpec& sensor) const {
  Kind kind;
  const auto radius = std::find(radii_.begin(), radii_.end(), sensor.fov_radius);
  if (radius == radii_.end()) {
    throw std::invalid_argument("greedy: a sensor's FoV radius was not precomputed");
  }
  kind.radius = static_cast<int>(radius - radii_.begin());
  if (options_.value == GreedyValue::kArrival) {
    const auto table = std::find_if(dynamics_.begin(), dynamics_.end(), [&](const auto& d) {
      return SameDynamics(d, sensor.dynamics);
    });
    if (table == dynamics_.end()) {
      throw std::invalid_argument("greedy: a sensor's dynamics were not precomputed");
    }
    kind.table = static_cast<int>(table - dynamics_.begin());
  }
  return kind;
}

double GreedyPrecomputation::ColumnValue(int radius_index, int candidate, int first_step) const {
  // Steps are 1-based (t_1 .. t_K); block b holds coverage indices [b stride, (b + 1) stride).
  const Column& column = values_->columns[radius_index][candidate];
  const int f = column.first_block;
  const int blocks = static_cast<int>(column.tail.size()) - 1 + f;
  const int index = TimeIndex(first_step);
  const int b = index / stride_;
  if (b < f) return column.tail.front();
  if (b >= blocks) return 0.0;
  const double block_total = column.tail[b - f] - column.tail[b + 1 - f];
  const int length = std::min(stride_, steps_ - b * stride_);
  const int counted = b * stride_ + length - index;
  return column.tail[b + 1 - f] + block_total * counted / length;
}

double GreedyPrecomputation::ExactValue(int radius_index, const Eigen::Vector2d& site,
                                        int first_step) const {
  double sum = 0.0;
  for (int k = TimeIndex(first_step); k < steps_; ++k) {
    sum += coverage_.Pd(k, site, radii_[radius_index]);
  }
  return sum * steps_per_time_;
}

int GreedyPrecomputation::FirstStep(const Kind& kind, const Eigen::Vector2d& start,
                                    const Eigen::Vector2d& site) const {
  if (kind.table < 0) return 1;  // kHorizon: the whole of (T0, Tf]
  // P_d counts from the first world step at or after arrival.
  const double steps = (*tables_)[kind.table].Steps(site - start);
  return std::max(1, static_cast<int>(std::ceil(steps - 1e-9)));
}

GreedyPlacement GreedyPrecomputation::Place(
    const sim::Scenario& scenario, const std::vector<Eigen::Vector2d>& starts,
    const std::function<void(int placed, double objective)>& on_site) const {
  const int n = scenario.NumSensors();
  if (static_cast<int>(starts.size()) != n) {
    throw std::invalid_argument("greedy: one start per sensor is required");
  }
  std::vector<Kind> kinds;
  for (const sim::SensorSpec& sensor : scenario.sensors) kinds.push_back(KindOf(sensor));
  const bool arrival = options_.value == GreedyValue::kArrival;
  const double inf = std::numeric_limits<double>::infinity();
  const double range = options_.comm_range > 0.0 ? options_.comm_range : inf;

  GreedyPlacement placement;
  std::vector<double> placed_radii;
  std::vector<char> free(n, 1);
  // Per candidate: min over placed sites of (distance - r_l), and whether one is within range.
  std::vector<double> clearance(candidates_.size(), inf);
  std::vector<char> in_range(candidates_.size(), 1);

  // Placed sites by square cell as wide as the largest separation, for the feasibility test
  // when no range has to be checked against every site.
  const double max_radius = *std::max_element(radii_.begin(), radii_.end());
  const double cell = 2.0 * max_radius;
  std::unordered_map<long long, std::vector<int>> placed_cells;
  const auto cell_of = [&](double x, double y) {
    return std::pair(static_cast<long long>(std::floor(x / cell)),
                     static_cast<long long>(std::floor(y / cell)));
  };
  const auto cell_key = [](long long cx, long long cy) { return (cx << 32) ^ (cy & 0xffffffffLL); };
  auto feasible = [&](const Eigen::Vector2d& s, double r, double hull) {
    if (s.x() < region_.x_min + hull || s.x() > region_.x_max - hull ||
        s.y() < region_.y_min + hull || s.y() > region_.y_max - hull) {
      return false;
    }
    if (!(range < inf)) {
      const auto [cx, cy] = cell_of(s.x(), s.y());
      for (long long y = cy - 1; y <= cy + 1; ++y) {
        for (long long x = cx - 1; x <= cx + 1; ++x) {
          const auto it = placed_cells.find(cell_key(x, y));
          if (it == placed_cells.end()) continue;
          for (const int l : it->second) {
            if ((s - placement.sites[l]).norm() < r + placed_radii[l]) return false;
          }
        }
      }
      return true;
    }
    bool reachable = placement.sites.empty();
    for (std::size_t l = 0; l < placement.sites.size(); ++l) {
      const double d = (s - placement.sites[l]).norm();
      if (d < r + placed_radii[l]) return false;
      reachable = reachable || d <= range;
    }
    return reachable;
  };

  // A vehicle's best (value, candidate) alone: the largest value over the candidates still
  // free for it, the first candidate in index order among equal ones (-1, -1: none is free).
  // A candidate closed for a radius stays closed: per radius, the scan order with closed
  // candidates skipped, open[p] leading from position p towards the next one not known closed
  // (path-halving, so each closed candidate is stepped over about once).
  std::vector<std::vector<int>> open(radii_.size());
  for (std::size_t ri = 0; ri < radii_.size(); ++ri) {
    open[ri].resize(values_->by_total[ri].size() + 1);
    std::iota(open[ri].begin(), open[ri].end(), 0);
  }
  const auto next_open = [&](int ri, int p) {
    std::vector<int>& next = open[ri];
    while (next[p] != p) p = next[p] = next[next[p]];
    return p;
  };
  const auto best_alone = [&](int v) {
    const int ri = kinds[v].radius;
    const double r = radii_[ri];
    const std::vector<double>& totals = values_->totals[ri];
    const std::vector<int>& order = values_->by_total[ri];
    const int count = static_cast<int>(order.size());
    std::pair<double, int> best(-1.0, -1);
    for (int p = next_open(ri, 0); p < count; p = next_open(ri, p + 1)) {
      const int c = order[p];
      if (totals[c] < best.first) break;  // this and every later one cannot reach the best
      if (clearance[c] < r) {
        open[ri][p] = p + 1;
        continue;
      }
      if (!in_range[c]) continue;
      const double value = ColumnValue(ri, c, FirstStep(kinds[v], starts[v], candidates_[c]));
      if (value > best.first || (value == best.first && c < best.second)) best = {value, c};
    }
    return best;
  };
  // With every free vehicle a taker (kArrival) and no range to keep, candidates only ever close,
  // so a vehicle's best stays its best until its candidate closes: kept per vehicle, recomputed
  // then. Otherwise (kHorizon's one taker per round, or a range that opens candidates) each
  // round scans afresh.
  const bool keep_bests = arrival && !(range < inf);
  std::vector<std::pair<double, int>> bests(n, {-1.0, -1});
  std::vector<char> stale(n, 1);

  double total = 0.0;
  for (int round = 0; round < n; ++round) {
    // Who may take this site: any free vehicle (kArrival), or sensor `round` (kHorizon).
    // The best value's first (vehicle, candidate) in index order, as a scan in that order would
    // keep: the same sites whatever order the candidates are visited in.
    double best_value = -1.0;
    int best_vehicle = -1;
    int best_candidate = -1;
    for (int v = 0; v < n; ++v) {
      if (arrival ? free[v] == 0 : v != round) continue;
      if (!keep_bests || stale[v]) {
        bests[v] = best_alone(v);
        stale[v] = 0;
      }
      if (best_vehicle < 0 || bests[v].first > best_value) {
        best_value = bests[v].first;
        best_vehicle = v;
        best_candidate = bests[v].second;
      }
    }
    const Kind& kind = kinds[best_vehicle];
    const double r = radii_[kind.radius];
    const double hull = scenario.sensors[best_vehicle].hull_radius;
    const Eigen::Vector2d& start = starts[best_vehicle];
    // Nothing feasible on the grid (too crowded): the vehicle stays where it starts (kArrival)
    // or goes to the region's centre; the separation cannot be kept then.
    Eigen::Vector2d site = best_candidate >= 0 ? candidates_[best_candidate]
                           : arrival           ? start
                                     : Eigen::Vector2d(0.5 * (region_.x_min + region_.x_max),
                                                       0.5 * (region_.y_min + region_.y_max));

    // Compass search on the exact per-step value, within the feasible set.
    double value = ExactValue(kind.radius, site, FirstStep(kind, start, site));
    if (best_candidate >= 0) {
      double step = 0.5 * options_.grid_spacing;
      int evaluations = 0;
      const Eigen::Vector2d directions[4] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
      while (step >= options_.refine_tolerance && evaluations < kMaxRefineEvaluations) {
        bool improved = false;
        for (const Eigen::Vector2d& d : directions) {
          const Eigen::Vector2d trial = site + step * d;
          if (!feasible(trial, r, hull)) continue;
          const double trial_value = ExactValue(kind.radius, trial, FirstStep(kind, start, trial));
          ++evaluations;
          if (trial_value > value) {
            site = trial;
            value = trial_value;
            improved = true;
            break;
          }
        }
        if (!improved) step *= 0.5;
      }
    }

    placement.sites.push_back(site);
    placement.vehicles.push_back(arrival ? best_vehicle : -1);
    placed_radii.push_back(r);
    free[best_vehicle] = 0;
    total += value;
    placement.objective.push_back(total / (steps_ * steps_per_time_));
    if (on_site) on_site(round + 1, placement.objective.back());
    const auto [site_cx, site_cy] = cell_of(site.x(), site.y());
    placed_cells[cell_key(site_cx, site_cy)].push_back(static_cast<int>(placement.sites.size()) -
                                                       1);
    const auto update = [&](std::size_t c) {
      const double d = (candidates_[c] - site).norm();
      clearance[c] = std::min(clearance[c], d - r);
      in_range[c] = (round == 0 ? d <= range : in_range[c] || d <= range) ? 1 : 0;
    };
    if (range < inf) {
      for (std::size_t c = 0; c < candidates_.size(); ++c) update(c);
    } else {
      // Only a clearance below the largest radius can close a candidate, and every candidate
      // stays in range: the candidates within r + max_radius of the site are all that change.
      const double reach = r + max_radius;
      const double h = candidate_spacing_;
      const int columns = candidate_columns_;
      const int rows = static_cast<int>(candidates_.size()) / columns;
      const int x_first =
          std::max(0, static_cast<int>(std::floor((site.x() - reach - region_.x_min) / h)) - 1);
      const int x_last = std::min(
          columns - 1, static_cast<int>(std::ceil((site.x() + reach - region_.x_min) / h)) + 1);
      const int y_first =
          std::max(0, static_cast<int>(std::floor((site.y() - reach - region_.y_min) / h)) - 1);
      const int y_last = std::min(
          rows - 1, static_cast<int>(std::ceil((site.y() + reach - region_.y_min) / h)) + 1);
      for (int iy = y_first; iy <= y_last; ++iy) {
        for (int ix = x_first; ix <= x_last; ++ix)
          update(static_cast<std::size_t>(iy) * columns + ix);
      }
    }
    for (int v = 0; v < n; ++v) {
      const int c = bests[v].second;
      if (free[v] && c >= 0 && clearance[c] < radii_[kinds[v].radius]) stale[v] = 1;
    }
  }
  return placement;
}

}  // namespace trackcover::planners
