#include "sites/separation_keeper.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace trackcover::planners {
namespace {

// Turns of the desired control tried in order, nearest first (degrees).
constexpr std::array<double, 11> kTurns = {30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};
// Full-speed headings for a vehicle whose tracker asks for (almost) nothing but must part.
constexpr int kHeadings = 12;

Eigen::Vector2d Clamped(const Eigen::Vector2d& u) {
  return u.cwiseMax(-1.0).cwiseMin(1.0);
}

// The vehicles by square cell of their positions at the start of a step, in one flat array
// (a counting sort): cells as wide as the largest separation distance.
class CellIndex {
 public:
  CellIndex(const std::vector<Eigen::Vector2d>& positions, double side) : side_(side) {
    x0_ = y0_ = std::numeric_limits<double>::infinity();
    double x1 = -x0_, y1 = -y0_;
    for (const Eigen::Vector2d& p : positions) {
      x0_ = std::min(x0_, p.x());
      y0_ = std::min(y0_, p.y());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    }
    nx_ = static_cast<int>((x1 - x0_) / side_) + 1;
    ny_ = static_cast<int>((y1 - y0_) / side_) + 1;
    first_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    std::vector<int> cell(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      cell[i] = Cell(positions[i]);
      ++first_[cell[i] + 1];
    }
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    members_.resize(positions.size());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (std::size_t i = 0; i < positions.size(); ++i)
      members_[fill[cell[i]]++] = static_cast<int>(i);
  }
  // Calls f(j) for every vehicle whose start-of-step position is within the square of half-width
  // `reach` around p (and some a little beyond).
  template <typename F>
  void ForNear(const Eigen::Vector2d& p, double reach, F&& f) const {
    const int x_first = std::max(0, Index(p.x() - reach - x0_));
    const int x_last = std::min(nx_ - 1, Index(p.x() + reach - x0_));
    const int y_first = std::max(0, Index(p.y() - reach - y0_));
    const int y_last = std::min(ny_ - 1, Index(p.y() + reach - y0_));
    for (int cy = y_first; cy <= y_last; ++cy) {
      for (int k = first_[cy * nx_ + x_first]; k < first_[cy * nx_ + x_last + 1]; ++k) {
        f(members_[k]);
      }
    }
  }

 private:
  int Index(double offset) const { return static_cast<int>(std::floor(offset / side_)); }
  int Cell(const Eigen::Vector2d& p) const {
    return std::clamp(Index(p.y() - y0_), 0, ny_ - 1) * nx_ +
           std::clamp(Index(p.x() - x0_), 0, nx_ - 1);
  }
  double side_;
  double x0_, y0_;
  int nx_ = 1, ny_ = 1;
  std::vector<int> first_;    // cell c's members are members_[first_[c] .. first_[c + 1])
  std::vector<int> members_;  // by cell, in vehicle order within one
};

}  // namespace

SeparationKeeper::SeparationKeeper(std::vector<sim::DiscreteDynamics> dynamics,
                                   std::vector<double> radii, std::vector<int> priority)
    : dynamics_(std::move(dynamics)), radii_(std::move(radii)), priority_(std::move(priority)) {
  if (dynamics_.size() != radii_.size() || priority_.size() != radii_.size()) {
    throw std::invalid_argument("SeparationKeeper: one dynamics, radius and rank per vehicle");
  }
  for (const sim::DiscreteDynamics& d : dynamics_) {
    const Eigen::MatrixXd position_input = d.bd.topRows(2);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(position_input,
                                                Eigen::ComputeFullU | Eigen::ComputeFullV);
    hold_.push_back(svd.solve(Eigen::MatrixXd::Identity(2, 2)));
    // Half of what the vehicle surely covers in a step from rest: the other half is its partner's.
    parting_.push_back(0.5 * svd.singularValues().minCoeff());
    input_reach_.push_back(std::sqrt(2.0) * svd.singularValues().maxCoeff());
  }
  for (const double r : radii_) max_radius_ = std::max(max_radius_, r);
  for (const double turn : kTurns) turns_.emplace_back(Eigen::Rotation2Dd(turn * M_PI / 180.0));
  for (int h = 0; h < kHeadings; ++h) {
    const double a = 2.0 * M_PI * h / kHeadings;
    const Eigen::Vector2d heading(std::cos(a), std::sin(a));
    headings_.push_back(heading / heading.cwiseAbs().maxCoeff());
  }
}

void SeparationKeeper::Filter(std::span<const Eigen::VectorXd> states,
                              std::span<Eigen::Vector2d> controls) const {
  const int n = static_cast<int>(radii_.size());
  if (static_cast<int>(states.size()) != n || static_cast<int>(controls.size()) != n) {
    throw std::invalid_argument("SeparationKeeper: one state and control per vehicle");
  }
  // Where each vehicle is: its next position once it has moved this step, else its present one.
  std::vector<Eigen::Vector2d> at(n);
  std::vector<Eigen::Vector2d> drift(n);  // next position under u = 0
  double max_move = 0.0;                  // how far any vehicle can get this step
  for (int i = 0; i < n; ++i) {
    at[i] = states[i].head<2>();
    drift[i] = (dynamics_[i].ad * states[i]).head<2>();
    max_move = std::max(max_move, (drift[i] - at[i]).norm() + input_reach_[i]);
  }
  const CellIndex cells(at, 2.0 * max_radius_);

  struct Neighbour {
    Eigen::Vector2d at;
    double keep2;  // squared distance to keep (parting first)
    double hold2;  // squared distance not to go below
  };
  std::vector<Neighbour> near;
  std::vector<Eigen::Vector2d> candidates;
  for (const int i : priority_) {
    const Eigen::Vector2d here = at[i];
    const Eigen::Matrix2d input = dynamics_[i].bd.topRows(2);
    // Every candidate lands within `move` of here; a neighbour has moved at most max_move.
    const double move = (drift[i] - here).norm() + input_reach_[i];
    near.clear();
    cells.ForNear(here, radii_[i] + max_radius_ + move + max_move, [&](int j) {
      if (j == i) return;
      const double keep = radii_[i] + radii_[j];
      const double now = (here - at[j]).norm();
      if (now >= keep + move) return;
      const double parting = now >= keep ? keep : std::min(keep, now + parting_[i]);
      const double holding = std::min(keep, now);
      near.push_back({at[j], parting * parting, holding * holding});
    });
    const Eigen::Vector2d wanted = Clamped(controls[i]);
    const auto lands = [&](const Eigen::Vector2d& u) {
      return Eigen::Vector2d(drift[i] + input * u);
    };
    const auto parts = [&](const Eigen::Vector2d& next) {
      for (const Neighbour& other : near) {
        if ((next - other.at).squaredNorm() < other.keep2) return false;
      }
      return true;
    };
    // A control that keeps clear is left exactly as the tracker gave it (the world clamps it).
    Eigen::Vector2d chosen = controls[i];
    if (!parts(lands(wanted))) {
      candidates.assign(1, wanted);  // it may still hold every distance
      const double size = wanted.cwiseAbs().maxCoeff();
      if (size > 1e-9) {
        for (const Eigen::Matrix2d& turn : turns_) {
          const Eigen::Vector2d turned = turn * wanted;
          candidates.push_back(turned * (size / turned.cwiseAbs().maxCoeff()));
        }
        candidates.push_back(0.5 * wanted);
        candidates.push_back(0.25 * wanted);
      }
      candidates.insert(candidates.end(), headings_.begin(), headings_.end());
      candidates.push_back(Clamped(hold_[i] * (here - drift[i])));
      // The first that parts; else the first that holds every distance; else the one that
      // comes least close (a vehicle that cannot hold its position).
      int first_holding = -1, best = 0;
      double best_slack = -std::numeric_limits<double>::infinity();
      bool parted = false;
      for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
        const Eigen::Vector2d next = lands(candidates[c]);
        if (parts(next)) {
          chosen = candidates[c];
          parted = true;
          break;
        }
        double slack = std::numeric_limits<double>::infinity();
        for (const Neighbour& other : near) {
          slack =
              std::min(slack, std::sqrt((next - other.at).squaredNorm()) - std::sqrt(other.hold2));
        }
        if (slack >= 0.0 && first_holding < 0) first_holding = c;
        if (slack > best_slack) {
          best_slack = slack;
          best = c;
        }
      }
      if (!parted) chosen = candidates[first_holding >= 0 ? first_holding : best];
    }
    controls[i] = chosen;
    at[i] = lands(Clamped(chosen));
  }
}

}  // namespace trackcover::planners
