#include "optimal_control/control_problem.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <memory>
#include <numeric>
#include <stdexcept>

namespace trackcover::planners {

ControlPlan BlockMeans(const ControlPlan& u, int factor) {
  const int steps = static_cast<int>(u.size());
  const std::size_t n = u.empty() ? 0 : u[0].size();
  ControlPlan means((steps + factor - 1) / factor, std::vector<Eigen::Vector2d>(n));
  for (int c = 0; c < static_cast<int>(means.size()); ++c) {
    const int end = std::min(steps, (c + 1) * factor);
    const int count = end - c * factor;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int k = c * factor; k < end; ++k) sum += u[k][i] / count;
      means[c][i] = sum;
    }
  }
  return means;
}

ControlPlan Repeated(const ControlPlan& coarse, int factor, int steps) {
  ControlPlan held(steps);
  for (int k = 0; k < steps; ++k) held[k] = coarse[k / factor];
  return held;
}

ControlProblem::ControlProblem(const sim::Scenario& scenario,
                               std::span<const Eigen::VectorXd> initial_states, double step_seconds,
                               int first_step, int steps, double alpha, int separation_substeps)
    : n_(scenario.NumSensors()),
      steps_(steps),
      substeps_(separation_substeps),
      first_step_(first_step),
      dt_(step_seconds),
      alpha_(alpha),
      max_radius_(0.0),
      initial_(initial_states.begin(), initial_states.end()) {
  if (separation_substeps < 1) {
    throw std::invalid_argument("ControlProblem: separation_substeps must be at least 1");
  }
  // The multiplier keys' bit fields (resource limits keep real problems far inside them).
  if (n_ > static_cast<int>(kPairMask) ||
      static_cast<double>(steps) * separation_substeps >= std::ldexp(1.0, 64 - 2 * kPairBits)) {
    throw std::invalid_argument("ControlProblem: too many sensors or separation times");
  }
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    radii_.push_back(sensor.fov_radius);
    max_radius_ = std::max(max_radius_, sensor.fov_radius);
    dynamics_.push_back(sensor.dynamics);
  }
}

ControlProblem::ControlProblem(const PlanningContext& context, const sim::Scenario& scenario,
                               std::span<const Eigen::VectorXd> initial_states, int grid_steps,
                               int first_step, int steps, double alpha, int separation_substeps)
    : ControlProblem(scenario, initial_states, (scenario.tf - scenario.t0) / grid_steps, first_step,
                     steps, alpha, separation_substeps) {
  if (grid_steps < 1 || first_step < 0 || first_step + steps > grid_steps) {
    throw std::invalid_argument("ControlProblem: steps beyond the coverage time grid");
  }
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    fields_.push_back(&context.CoverageField(grid_steps, sensor.fov_radius));
  }
  Discretise();
  BuildRamps();
}

ControlProblem::ControlProblem(const sim::Scenario& scenario,
                               std::span<const Eigen::VectorXd> initial_states,
                               std::vector<std::shared_ptr<const sim::CoverageField>> fields,
                               double step_seconds, int steps, double alpha,
                               int separation_substeps)
    : ControlProblem(scenario, initial_states, step_seconds, 0, steps, alpha, separation_substeps) {
  if (steps < 1 || !(step_seconds > 0.0) || static_cast<int>(fields.size()) != n_) {
    throw std::invalid_argument(
        "ControlProblem: one field per sensor and at least one interval of positive length");
  }
  for (int i = 0; i < n_; ++i) {
    if (!fields[i] || fields[i]->Radius() != radii_[i] || fields[i]->NumTimes() < steps) {
      throw std::invalid_argument(
          "ControlProblem: a field of another radius, or with fewer times than intervals");
    }
    fields_.push_back(fields[i].get());
  }
  owned_fields_ = std::move(fields);
  Discretise();
  BuildRamps();
}

void ControlProblem::Discretise() {
  discrete_.clear();
  partial_.clear();
  for (const sim::VehicleDynamics& dynamics : dynamics_) {
    discrete_.push_back(sim::Discretize(dynamics, dt_));
    std::vector<sim::DiscreteDynamics> partial;
    for (int j = 0; j + 1 < substeps_; ++j) {
      partial.push_back(sim::Discretize(dynamics, dt_ * (j + 1) / substeps_));
    }
    partial.push_back(discrete_.back());
    partial_.push_back(std::move(partial));
  }
}

void ControlProblem::BuildRamps() {
  // Pairs that start too close part at half the rate the dynamics surely allow: the distance a
  // vehicle covers in time t from rest is at least the smallest singular value of the position
  // rows of B_d(t) (any unit direction fits the box). A vehicle cannot flee several partners at
  // that rate at once: in a cluster of m vehicles that start too close (linked by such pairs),
  // each pair parts at 1/(m - 1) of it, which a chain spreading from its middle, or a star from
  // its centre, meets with every vehicle at half its reach.
  const double fine_dt = dt_ / substeps_;
  const int rows = steps_ * substeps_;
  // Per model and row, filled as far as needed: a matrix exponential and an SVD per entry, so
  // vehicles of one model (usually all of them) share a table.
  std::vector<int> model_of(n_);
  std::vector<int> models;  // a vehicle of each model
  for (int i = 0; i < n_; ++i) {
    const auto same = std::find_if(models.begin(), models.end(), [&](int j) {
      const sim::VehicleDynamics& x = dynamics_[j];
      const sim::VehicleDynamics& y = dynamics_[i];
      return x.a.rows() == y.a.rows() && x.b.cols() == y.b.cols() && x.a == y.a && x.b == y.b;
    });
    model_of[i] = static_cast<int>(same - models.begin());
    if (same == models.end()) models.push_back(i);
  }
  std::vector<std::vector<double>> reach(models.size());
  auto reach_at = [&](int i, int m) {
    std::vector<double>& table = reach[model_of[i]];
    while (static_cast<int>(table.size()) <= m) {
      const double t = (static_cast<double>(table.size()) + 1) * fine_dt;
      const sim::DiscreteDynamics d = sim::Discretize(dynamics_[models[model_of[i]]], t);
      table.push_back(
          Eigen::JacobiSVD<Eigen::MatrixXd>(d.bd.topRows(2)).singularValues().minCoeff());
    }
    return table[m];
  };
  std::vector<std::pair<int, int>> close;
  for (int i = 0; i < n_; ++i) {
    for (int l = i + 1; l < n_; ++l) {
      const double start = (initial_[i].head<2>() - initial_[l].head<2>()).norm();
      if (start < radii_[i] + radii_[l]) close.emplace_back(i, l);
    }
  }
  std::vector<int> parent(n_);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [i, l] : close) parent[root(i)] = root(l);
  std::vector<int> cluster_size(n_, 0);
  for (int i = 0; i < n_; ++i) ++cluster_size[root(i)];
  // `close` runs in (i, l) order, so each vehicle's ramps come together.
  ramps_first_.assign(static_cast<std::size_t>(n_) + 1, 0);
  std::vector<std::vector<double>> values;  // per ramp, its rows
  for (const auto& [i, l] : close) {
    const double start = (initial_[i].head<2>() - initial_[l].head<2>()).norm();
    const double full = radii_[i] + radii_[l];
    const double rate = 0.5 / std::max(1, cluster_size[root(i)] - 1);
    std::vector<double> ramp_rows;
    for (int m = 0; m < rows; ++m) {
      const double required = start + rate * (reach_at(i, m) + reach_at(l, m));
      if (required >= full) break;
      ramp_rows.push_back(required);
    }
    if (ramp_rows.empty()) continue;
    ramps_.push_back({l});
    ++ramps_first_[i + 1];
    ramp_rows_ = std::max(ramp_rows_, static_cast<int>(ramp_rows.size()));
    values.push_back(std::move(ramp_rows));
  }
  std::partial_sum(ramps_first_.begin(), ramps_first_.end(), ramps_first_.begin());
  // Row-major, each ramp past its end holding r_i + r_l: an evaluation reads one row's values
  // at a time, in the pairs' search order, so they are best together (pair-major, a row's
  // reads missed the caches, 40% of an evaluation at n = 5000).
  ramp_values_.assign(static_cast<std::size_t>(ramp_rows_) * ramps_.size(), 0.0);
  for (int i = 0; i < n_; ++i) {
    for (int r = ramps_first_[i]; r < ramps_first_[i + 1]; ++r) {
      const double full = radii_[i] + radii_[ramps_[r].partner];
      for (int m = 0; m < ramp_rows_; ++m) {
        const bool on_ramp = m < static_cast<int>(values[r].size());
        ramp_values_[static_cast<std::size_t>(m) * ramps_.size() + r] =
            on_ramp ? values[r][m] : full;
      }
    }
  }
}

bool ControlProblem::CanCoarsen(int factor) const {
  return factor > 1 && steps_ % factor == 0 && first_step_ % factor == 0;
}

ControlProblem ControlProblem::Coarsened(int factor) const {
  if (!CanCoarsen(factor)) {
    throw std::invalid_argument(
        "ControlProblem::Coarsened: the factor must exceed 1 and divide the steps and the first "
        "step");
  }
  ControlProblem coarse = *this;  // the same vehicles, starts and coverage fields
  coarse.steps_ = steps_ / factor;
  coarse.first_step_ = first_step_ / factor;
  coarse.stride_ = stride_ * factor;
  coarse.dt_ = dt_ * factor;
  // The same separation times, so the same rows and the same ramps (copied, not rebuilt).
  coarse.substeps_ = substeps_ * factor;
  coarse.Discretise();
  return coarse;
}

double ControlProblem::Required(int m, int i, int l) const {
  const double full = radii_[i] + radii_[l];
  if (m >= ramp_rows_) return full;
  for (int r = ramps_first_[i]; r < ramps_first_[i + 1]; ++r) {
    const Ramp& ramp = ramps_[r];
    if (ramp.partner == l) return ramp_values_[static_cast<std::size_t>(m) * ramps_.size() + r];
  }
  return full;
}

namespace {

// One vehicle's positions at the separation times, with fixed-size matrices for the common
// state sizes (the rollout and the costate run once per evaluation for every vehicle).
template <int NX>
void RolloutVehicle(const Eigen::VectorXd& start, const std::vector<sim::DiscreteDynamics>& partial,
                    const ControlPlan& u, int i, int n, Eigen::Vector2d* fine) {
  using State = Eigen::Matrix<double, NX, 1>;
  using StateMatrix = Eigen::Matrix<double, NX, NX>;
  using InputMatrix = Eigen::Matrix<double, NX, 2>;
  const int h = static_cast<int>(partial.size());
  std::vector<StateMatrix> ad;
  std::vector<InputMatrix> bd;
  for (const sim::DiscreteDynamics& d : partial) {
    ad.emplace_back(d.ad);
    bd.emplace_back(d.bd);
  }
  State s = start;
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (int j = 0; j + 1 < h; ++j) {
      fine[(k * h + j) * n + i] = (ad[j] * s + bd[j] * u[k][i]).template head<2>();
    }
    s = ad[h - 1] * s + bd[h - 1] * u[k][i];
    fine[(k * h + h - 1) * n + i] = s.template head<2>();
  }
}

// The costate recursion of one vehicle (see Evaluate), fixed-size like RolloutVehicle.
// g holds dPhi/ds_i at the separation times, row-major like the rollout.
template <int NX>
void CostateVehicle(const std::vector<sim::DiscreteDynamics>& partial, const ControlPlan& u, int i,
                    int n, double control_weight, const std::vector<Eigen::Vector2d>& g,
                    ControlPlan* grad, ControlPlan* costate_b) {
  using State = Eigen::Matrix<double, NX, 1>;
  using StateMatrix = Eigen::Matrix<double, NX, NX>;
  using InputMatrix = Eigen::Matrix<double, NX, 2>;
  const int h = static_cast<int>(partial.size());
  const int nx = static_cast<int>(partial.back().ad.rows());
  std::vector<StateMatrix> ad_t;
  std::vector<InputMatrix> bd;
  for (const sim::DiscreteDynamics& d : partial) {
    ad_t.emplace_back(d.ad.transpose());
    bd.emplace_back(d.bd);
  }
  State lambda = State::Zero(nx);
  State inner_state = State::Zero(nx);  // interval k + 1's inner times, part of lambda_{k+1}
  State position_gradient = State::Zero(nx);
  for (int k = static_cast<int>(u.size()) - 1; k >= 0; --k) {
    lambda = ad_t[h - 1] * lambda + inner_state;
    lambda.template head<2>() += g[(k * h + h - 1) * n + i];
    Eigen::Vector2d btl = bd[h - 1].transpose() * lambda;  // lambda_{k+1}, the paper's indexing
    inner_state.setZero();
    for (int j = 0; j + 1 < h; ++j) {
      const Eigen::Vector2d& gj = g[(k * h + j) * n + i];
      if (gj.isZero()) continue;
      position_gradient.template head<2>() = gj;
      inner_state += ad_t[j] * position_gradient;
      btl += bd[j].transpose() * position_gradient;
    }
    if (costate_b) (*costate_b)[k][i] = btl;
    if (grad) (*grad)[k][i] = btl - control_weight * u[k][i];
  }
}

}  // namespace

// The pairs of one separation-time row that carry a multiplier, as bits over i * n + l: the
// near-pair sweep asks about each pair it finds, hundreds of times per row at n = 200, and a
// bit costs less than a binary search over the row's multipliers.
class RowPairMarks {
 public:
  using Multipliers = std::vector<std::pair<std::uint64_t, double>>;
  explicit RowPairMarks(int n) : n_(static_cast<std::size_t>(n)), bits_((n_ * n_ + 63) / 64, 0) {}
  // Marks the pairs of row m's multipliers, the range that starts at `first`, and returns its end.
  Multipliers::const_iterator Mark(Multipliers::const_iterator first,
                                   Multipliers::const_iterator last, int m) {
    const auto end = std::partition_point(first, last, [&](const auto& entry) {
      return entry.first < ControlProblem::Key(m + 1, 0, 0);
    });
    Set(first, end, true);
    return end;
  }
  // Clears what Mark(first, ...) marked.
  void Clear(Multipliers::const_iterator first, Multipliers::const_iterator end) {
    Set(first, end, false);
  }
  bool Has(int i, int l) const {
    const std::size_t bit = static_cast<std::size_t>(i) * n_ + l;
    return (bits_[bit / 64] >> (bit % 64)) & 1u;
  }

 private:
  void Set(Multipliers::const_iterator first, Multipliers::const_iterator end, bool on) {
    for (auto it = first; it != end; ++it) {
      const auto [m, i, l] = ControlProblem::Unkey(it->first);
      const std::size_t bit = static_cast<std::size_t>(i) * n_ + l;
      if (on) {
        bits_[bit / 64] |= std::uint64_t{1} << (bit % 64);
      } else {
        bits_[bit / 64] &= ~(std::uint64_t{1} << (bit % 64));
      }
    }
  }

  std::size_t n_;
  std::vector<std::uint64_t> bits_;
};

void ControlProblem::RolloutVehicles(const ControlPlan& u, int first, int last,
                                     Eigen::Vector2d* fine) const {
  for (int i = first; i < last; ++i) {
    switch (discrete_[i].ad.rows()) {
      case 2:
        RolloutVehicle<2>(initial_[i], partial_[i], u, i, n_, fine);
        break;
      case 4:
        RolloutVehicle<4>(initial_[i], partial_[i], u, i, n_, fine);
        break;
      default:
        RolloutVehicle<Eigen::Dynamic>(initial_[i], partial_[i], u, i, n_, fine);
    }
  }
}

void ControlProblem::FlatRollout(const ControlPlan& u, std::vector<Eigen::Vector2d>& fine) const {
  fine.resize(static_cast<std::size_t>(steps_) * substeps_ * n_);
  RolloutVehicles(u, 0, n_, fine.data());
}

sim::NetworkPositions ControlProblem::FineRollout(const ControlPlan& u) const {
  std::vector<Eigen::Vector2d> flat;
  FlatRollout(u, flat);
  sim::NetworkPositions fine(static_cast<std::size_t>(steps_) * substeps_);
  for (std::size_t m = 0; m < fine.size(); ++m) {
    fine[m].assign(flat.begin() + m * n_, flat.begin() + (m + 1) * n_);
  }
  return fine;
}

template <typename F>
void ControlProblem::CellPairs(int m, const Eigen::Vector2d* row, double slack, Sweep& sweep,
                               F&& f) const {
  const double reach_max = 2.0 * max_radius_ + slack;
  const double reach2 = reach_max * reach_max;
  double x_low = row[0].x(), x_high = x_low, y_low = row[0].y(), y_high = y_low;
  for (int a = 1; a < n_; ++a) {
    x_low = std::min(x_low, row[a].x());
    x_high = std::max(x_high, row[a].x());
    y_low = std::min(y_low, row[a].y());
    y_high = std::max(y_high, row[a].y());
  }
  // Cells wider than the reach still hold every partner in the 3 x 3 around a sensor: wider
  // ones where the sensors spread so far that cells would outnumber them many times over.
  const double extent_x = x_high - x_low, extent_y = y_high - y_low;
  const double side = std::max({reach_max, std::sqrt(extent_x * extent_y / (4.0 * n_)),
                                std::max(extent_x, extent_y) / (4.0 * n_)});
  const int nx = static_cast<int>(extent_x / side) + 1;
  const int ny = static_cast<int>(extent_y / side) + 1;
  sweep.cell_first.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  sweep.cell_of.resize(n_);
  for (int a = 0; a < n_; ++a) {
    const int cx = std::min(nx - 1, static_cast<int>((row[a].x() - x_low) / side));
    const int cy = std::min(ny - 1, static_cast<int>((row[a].y() - y_low) / side));
    sweep.cell_of[a] = cy * nx + cx;
    ++sweep.cell_first[sweep.cell_of[a] + 1];
  }
  std::partial_sum(sweep.cell_first.begin(), sweep.cell_first.end(), sweep.cell_first.begin());
  sweep.cell_fill.assign(sweep.cell_first.begin(), sweep.cell_first.end() - 1);
  sweep.members.resize(n_);
  for (int a = 0; a < n_; ++a) sweep.members[sweep.cell_fill[sweep.cell_of[a]]++] = a;
  const auto visit = [&](int a, int b) {
    const double d2 = (row[b] - row[a]).squaredNorm();
    if (d2 >= reach2) return;
    const int i = std::min(a, b);
    const int l = std::max(a, b);
    const double full = radii_[i] + radii_[l] + slack;
    if (d2 >= full * full) return;
    const double required = Required(m, i, l);
    if (d2 >= (required + slack) * (required + slack)) return;
    f(i, l, d2, required);
  };
  // Cell by cell, each sensor with the later ones of its cell and every one of the four cells
  // after it (right; below left, below, below right): each pair once.
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const int cell = cy * nx + cx;
      const int first = sweep.cell_first[cell], last = sweep.cell_first[cell + 1];
      for (int p = first; p < last; ++p) {
        const int a = sweep.members[p];
        for (int q = p + 1; q < last; ++q) visit(a, sweep.members[q]);
        if (cx + 1 < nx) {
          for (int q = sweep.cell_first[cell + 1]; q < sweep.cell_first[cell + 2]; ++q) {
            visit(a, sweep.members[q]);
          }
        }
        if (cy + 1 < ny) {
          const int below = cell + nx;
          const int from = sweep.cell_first[cx > 0 ? below - 1 : below];
          const int to = sweep.cell_first[(cx + 1 < nx ? below + 1 : below) + 1];
          for (int q = from; q < to; ++q) visit(a, sweep.members[q]);
        }
      }
    }
  }
}

template <typename F>
void ControlProblem::ForNearPairs(int m, const Eigen::Vector2d* row, double slack, Sweep& sweep,
                                  F&& f) const {
  if (n_ >= cell_search_sensors_) {
    CellPairs(m, row, slack, sweep, f);
    return;
  }
  // Sweep over x: only pairs whose x-distance is below the largest reach can interact.
  // The order of the previous row is nearly right for the next (vehicles move little per
  // step), so insertion sort is about linear; the order is a strict total one, so the result
  // does not depend on where it started.
  std::vector<int>& order = sweep.order;
  if (static_cast<int>(order.size()) != n_) {
    order.resize(n_);
    std::iota(order.begin(), order.end(), 0);
  }
  // The keys in the previous row's order, sorted along with it: the comparisons read them in
  // sequence, not through `order`.
  sweep.x.resize(n_);
  sweep.y.resize(n_);
  for (int a = 0; a < n_; ++a) sweep.x[a] = row[order[a]].x();
  for (int a = 1; a < n_; ++a) {
    const int moving = order[a];
    const double key = sweep.x[a];
    int b = a;
    for (; b > 0 && (key < sweep.x[b - 1] || (key == sweep.x[b - 1] && moving < order[b - 1]));
         --b) {
      order[b] = order[b - 1];
      sweep.x[b] = sweep.x[b - 1];
    }
    order[b] = moving;
    sweep.x[b] = key;
  }
  for (int a = 0; a < n_; ++a) sweep.y[a] = row[order[a]].y();
  const double reach_max = 2.0 * max_radius_ + slack;
  const double reach2 = reach_max * reach_max;
  std::vector<int>& close = sweep.close;
  close.resize(n_);
  int end = 0;
  for (int a = 0; a < n_; ++a) {
    const double xa = sweep.x[a];
    const double ya = sweep.y[a];
    // The window's end only moves right as a does (x is sorted).
    end = std::max(end, a + 1);
    while (end < n_ && sweep.x[end] - xa <= reach_max) ++end;
    // Within the x window, the few within reach are gathered without a branch per pair: in a
    // crowd most of the window fails on y, at random, which a branch would mispredict.
    int count = 0;
    for (int b = a + 1; b < end; ++b) {
      const double dx = sweep.x[b] - xa;
      const double dy = sweep.y[b] - ya;
      close[count] = b;
      count += dx * dx + dy * dy < reach2 ? 1 : 0;
    }
    for (int c = 0; c < count; ++c) {
      const int b = close[c];
      const double dx = sweep.x[b] - xa;
      const double dy = sweep.y[b] - ya;
      // (s_b - s_a)^2 is the pair's squared distance to the bit, whichever way round.
      const double d2 = dx * dx + dy * dy;
      const int i = std::min(order[a], order[b]);
      const int l = std::max(order[a], order[b]);
      // Required never exceeds r_i + r_l: most pairs are out of reach without looking it up.
      const double full = radii_[i] + radii_[l] + slack;
      if (d2 >= full * full) continue;
      const double required = Required(m, i, l);
      if (d2 >= (required + slack) * (required + slack)) continue;
      f(i, l, d2, required);
    }
  }
}

double ControlProblem::MaxViolation(const ControlPlan& u) const {
  std::vector<Eigen::Vector2d> fine;
  FlatRollout(u, fine);
  Sweep sweep;
  double worst = 0.0;
  for (int m = 0; m < steps_ * substeps_; ++m) {
    ForNearPairs(m, &fine[m * n_], 0.0, sweep, [&](int, int, double d2, double required) {
      worst = std::max(worst, required * required - d2);
    });
  }
  return worst;
}

// What one part of an evaluation keeps between calls: its sweep, its multiplier marks, and the
// terms whose sums must come out in the one-thread order.
struct ControlProblem::PartScratch {
  explicit PartScratch(int n) : marks(n) {}
  Sweep sweep;
  RowPairMarks marks;
  std::vector<double> penalty_terms;  // in the order the one-thread evaluation adds them
  double max_violation = 0.0;
};

void ControlProblem::SplitEvaluations(std::shared_ptr<WorkSplit> split) {
  split_ = std::move(split);
}

void ControlProblem::RunParts(const std::function<void(int part, int parts)>& job) const {
  if (!split_ || split_->Parts() == 1) {
    job(0, 1);
    return;
  }
  const int parts = split_->Parts();
  split_->Run([&](int part) { job(part, parts); });
}

ProblemValue ControlProblem::Evaluate(const ControlPlan& u, const SeparationMultipliers& mult,
                                      ControlPlan* grad, ControlPlan* costate_b) const {
  const int h = substeps_;
  const int rows = steps_ * h;
  const double inv_k = 1.0 / steps_;
  const bool want_grad = grad || costate_b;
  const bool penalised = mult.rho > 0.0;
  const auto share = [](int count, int part, int parts) {
    return std::pair(static_cast<int>(static_cast<long long>(count) * part / parts),
                     static_cast<int>(static_cast<long long>(count) * (part + 1) / parts));
  };
  std::vector<Eigen::Vector2d>& fine = scratch_positions_;
  fine.resize(static_cast<std::size_t>(rows) * n_);
  RunParts([&](int part, int parts) {
    const auto [first, last] = share(n_, part, parts);
    RolloutVehicles(u, first, last, fine.data());
  });
  auto at = [&](int m, int i) -> const Eigen::Vector2d& { return fine[m * n_ + i]; };
  // dPhi/ds_i at every separation time (row m = k h + j); the coverage terms sit on the rows
  // j = h - 1, the interval ends t_{k+1}.
  std::vector<Eigen::Vector2d>& g = scratch_gradient_;
  if (want_grad) {
    g.resize(static_cast<std::size_t>(rows) * n_);
  } else {
    g.clear();
  }
  // Sums whose order fixes their last bits are added up after the parts, in the order one
  // thread takes: per (k, i) the coverage and control terms, per pair the penalty terms.
  std::vector<double>& coverage_terms = scratch_coverage_;
  std::vector<double>& control_terms = scratch_control_;
  coverage_terms.resize(static_cast<std::size_t>(steps_) * n_);
  control_terms.resize(static_cast<std::size_t>(steps_) * n_);
  const int parts = split_ ? split_->Parts() : 1;
  while (static_cast<int>(scratch_parts_.size()) < parts) {
    scratch_parts_.push_back(std::make_shared<PartScratch>(n_));
  }
  // Each part takes whole control intervals: their coverage terms, then the separation rows
  // inside them, so a gradient entry gets its terms in the one-thread order.
  RunParts([&](int part, int parts_now) {
    const auto [k_first, k_last] = share(steps_, part, parts_now);
    PartScratch& scratch = *scratch_parts_[part];
    if (want_grad) {
      std::fill(g.begin() + static_cast<std::ptrdiff_t>(k_first) * h * n_,
                g.begin() + static_cast<std::ptrdiff_t>(k_last) * h * n_, Eigen::Vector2d::Zero());
    }
    for (int k = k_first; k < k_last; ++k) {
      const int m = k * h + h - 1;
      for (int i = 0; i < n_; ++i) {
        // The next interval's look-up for this sensor, n look-ups ahead: the tables of a long
        // horizon are far larger than the caches.
        if (k + 1 < steps_) fields_[i]->Prefetch(FieldTime(k + 1), at(m + h, i));
        Eigen::Vector2d dp;
        coverage_terms[k * n_ + i] = Pd(k, i, at(m, i), want_grad ? &dp : nullptr);
        if (want_grad) g[m * n_ + i] += inv_k * dp;
        control_terms[k * n_ + i] = alpha_ * u[k][i].squaredNorm();
      }
    }
    // AL term psi(h) = (max(0, gamma + rho h)^2 - gamma^2) / (2 rho): pairs within the margin
    // of touching, plus every pair that still carries a multiplier. Weighted like a coverage
    // term.
    scratch.penalty_terms.clear();
    scratch.max_violation = 0.0;
    auto add_pair = [&](int m, int i, int l, double required, double gamma) {
      const Eigen::Vector2d apart = at(m, i) - at(m, l);
      const double d = apart.norm();
      const double gap = required + mult.margin - d;
      const double active = std::max(0.0, gamma + mult.rho * gap);
      scratch.penalty_terms.push_back((active * active - gamma * gamma) / (2.0 * mult.rho * h));
      if (want_grad && active > 0.0) {
        // dpsi/dh = active, dh/ds_i = -(s_i - s_l) / d; sensors at one point part along a
        // fixed direction per pair, so the push never vanishes.
        const double angle = 2.399963229728653 * static_cast<double>(i * n_ + l);
        const Eigen::Vector2d unit = d > 1e-9 ? Eigen::Vector2d(apart / d)
                                              : Eigen::Vector2d(std::cos(angle), std::sin(angle));
        g[m * n_ + i] += (inv_k / h) * active * unit;
        g[m * n_ + l] -= (inv_k / h) * active * unit;
      }
    };
    // Row by row: the near pairs without a multiplier, then the row's pairs that carry one.
    const int m_first = k_first * h;
    auto carried =
        std::lower_bound(mult.gamma.cbegin(), mult.gamma.cend(), Key(m_first, 0, 0),
                         [](const auto& entry, std::uint64_t key) { return entry.first < key; });
    for (int m = m_first; m < k_last * h; ++m) {
      const auto row_end = penalised ? scratch.marks.Mark(carried, mult.gamma.cend(), m) : carried;
      ForNearPairs(m, &fine[m * n_], penalised ? mult.margin : 0.0, scratch.sweep,
                   [&](int i, int l, double d2, double required) {
                     scratch.max_violation =
                         std::max(scratch.max_violation, required * required - d2);
                     if (penalised && !scratch.marks.Has(i, l)) add_pair(m, i, l, required, 0.0);
                   });
      for (auto it = carried; it != row_end; ++it) {
        const auto [row, i, l] = Unkey(it->first);
        add_pair(row, i, l, Required(row, i, l), it->second);
      }
      scratch.marks.Clear(carried, row_end);
      carried = row_end;
    }
  });
  ProblemValue value;
  for (std::size_t e = 0; e < coverage_terms.size(); ++e) {
    value.coverage += coverage_terms[e];
    value.control_cost += control_terms[e];
  }
  for (int part = 0; part < parts; ++part) {
    for (const double term : scratch_parts_[part]->penalty_terms) value.penalty += term;
    value.max_violation = std::max(value.max_violation, scratch_parts_[part]->max_violation);
  }
  value.coverage *= inv_k;
  value.control_cost *= inv_k;
  value.penalty *= inv_k;
  value.merit = value.coverage - value.control_cost - value.penalty;
  if (!want_grad) return value;

  // Costate, backward from Tf: lambda_K = C^T g_K, lambda_k = A_d^T lambda_{k+1} + C^T g_k, and
  // dPhi/du_k = B_d^T lambda_{k+1} - (2 alpha / K) u_k. A separation time inside interval k,
  // s = A_j s_k + B_j u_k, adds A_j^T C^T g to lambda_k and B_j^T C^T g to dPhi/du_k.
  // Shaped in place: callers pass the same plans every iteration, and every entry is written.
  const auto shape = [&](ControlPlan* plan) {
    if (!plan) return;
    plan->resize(steps_);
    for (auto& row : *plan) row.resize(n_);
  };
  shape(grad);
  shape(costate_b);
  const double control_weight = 2.0 * alpha_ * inv_k;
  RunParts([&](int part, int parts_now) {
    const auto [first, last] = share(n_, part, parts_now);
    for (int i = first; i < last; ++i) {
      switch (discrete_[i].ad.rows()) {
        case 2:
          CostateVehicle<2>(partial_[i], u, i, n_, control_weight, g, grad, costate_b);
          break;
        case 4:
          CostateVehicle<4>(partial_[i], u, i, n_, control_weight, g, grad, costate_b);
          break;
        default:
          CostateVehicle<Eigen::Dynamic>(partial_[i], u, i, n_, control_weight, g, grad, costate_b);
      }
    }
  });
  return value;
}

void ControlProblem::UpdateMultipliers(const ControlPlan& u, SeparationMultipliers& mult) const {
  std::vector<Eigen::Vector2d> fine;
  FlatRollout(u, fine);
  auto gap = [&](int m, int i, int l) {
    return Required(m, i, l) + mult.margin - (fine[m * n_ + i] - fine[m * n_ + l]).norm();
  };
  for (auto& [key, gamma] : mult.gamma) {
    const auto [m, i, l] = Unkey(key);
    gamma = std::max(0.0, gamma + mult.rho * gap(m, i, l));
  }
  // Pairs that come within the margin of touching join with their first-order multiplier.
  std::vector<std::pair<std::uint64_t, double>> joining;
  Sweep sweep;
  RowPairMarks marks(n_);
  auto carried = mult.gamma.cbegin();
  for (int m = 0; m < steps_ * substeps_; ++m) {
    const auto row_end = marks.Mark(carried, mult.gamma.cend(), m);
    ForNearPairs(m, &fine[m * n_], mult.margin, sweep, [&](int i, int l, double, double) {
      if (!marks.Has(i, l)) joining.emplace_back(Key(m, i, l), mult.rho * gap(m, i, l));
    });
    marks.Clear(carried, row_end);
    carried = row_end;
  }
  std::sort(joining.begin(), joining.end());
  std::vector<std::pair<std::uint64_t, double>> merged;
  merged.reserve(mult.gamma.size() + joining.size());
  std::merge(mult.gamma.begin(), mult.gamma.end(), joining.begin(), joining.end(),
             std::back_inserter(merged));
  std::erase_if(merged, [](const auto& entry) { return entry.second <= 0.0; });
  mult.gamma = std::move(merged);
}

}  // namespace trackcover::planners
