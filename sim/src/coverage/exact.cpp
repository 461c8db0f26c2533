// The reference P_d: eq. 14 with the outer integral over segment origins x_j written in the
// sensor-relative variable d = s - x_j,
//   P_d(s) = int G(d) f_Xj(s - d) dd,   G(d) = heading/velocity cone integral (coverage_cone),
// on a polar product-Gauss rule in d whose pieces end at every kink of G. The nodes do not
// move with s, so dP_d/ds = int G(d) grad f_Xj(s - d) dd is the exact derivative of the value
// computed, through the C2 spline of the belief grid.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "coverage/cone.hpp"
#include "coverage/impl.hpp"
#include "coverage/quadrature.hpp"
#include "coverage/spline.hpp"

namespace trackcover::sim {
namespace {

using coverage_detail::CachedGaussRule;
using coverage_detail::GaussRule;
using coverage_detail::kMaxCachedGaussNodes;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Cuts {
  std::array<double, 24> v{};
  int n = 0;
  void Add(double x) {
    if (n < static_cast<int>(v.size())) v[n++] = x;
  }
  void SortUnique() {
    std::sort(v.begin(), v.begin() + n);
    n = static_cast<int>(std::unique(v.begin(), v.begin() + n) - v.begin());
  }
};

int NodesFor(double length, double spacing, int min_nodes) {
  const double n = std::ceil(length / spacing) + 1.0;
  return static_cast<int>(
      std::clamp(n, static_cast<double>(min_nodes), static_cast<double>(kMaxCachedGaussNodes)));
}

// A piece [c - h, c + h] through x in [-1, 1] with y = c + h sin(pi x / 2): G's kinks at the
// piece ends are tangencies where the integrand goes like sqrt(distance); the map makes that
// smooth in x, so Gauss keeps converging fast. Returns the node and its dy/dx.
struct Mapped {
  double y;
  double dy;
};
inline Mapped SineMap(double c, double h, double x) {
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  return {c + h * std::sin(kHalfPi * x), h * kHalfPi * std::cos(kHalfPi * x)};
}
// The map stretches the middle of a piece by pi/2: node counts follow.
constexpr double kSineStretch = 0.5 * std::numbers::pi;

// Smooth pieces longer than this many node spacings are split.
constexpr double kMaxPieceSpacings = 8.0;
// Sub-pieces of one piece, and trapezoid nodes of one ring, at most (2^40): their indices are
// doubles, which count exactly only to 2^53. Only radii beyond ~10^13 m reach it, where a
// double no longer resolves the belief's cells anyway.
constexpr double kMaxParts = 1099511627776.0;

class ExactIntegrator {
 public:
  ExactIntegrator(const CoverageModel::Impl& model, int j, double tau, double r)
      : model_(model),
        coef_(model.coef[j]),
        interval_(model.target.intervals[j]),
        tau_(tau),
        r_(r),
        spacing_(model.exact_node_spacing),
        cone_(interval_, tau > 0.0 ? tau : 1.0, r, model.settings.cone_nodes) {}

  double Run(const Eigen::Vector2d& s, Eigen::Vector2d* grad) {
    s_ = s;
    p_ = 0.0;
    g_.setZero();
    const double v_lo = interval_.speed.low;
    const double v_hi = interval_.speed.high;
    if (!LocateSupport()) {
      if (grad) grad->setZero();
      return 0.0;  // nothing of f_Xj within reach
    }
    // A disk that holds every point the target can reach (f_Xj's support moved by up to
    // tau v_hi) has G = 1 wherever f_Xj is not 0: P_d is f_Xj's whole mass, the integral of its
    // spline, h^2 sum c. The quadrature would need ~(r / spacing)^2 nodes to find that.
    if (d_max_ + std::max(0.0, tau_) * std::max(0.0, v_hi) <= r_) {
      if (grad) grad->setZero();
      return model_.grid.CellArea() * std::accumulate(coef_.v.begin(), coef_.v.end(), 0.0);
    }
    if (tau_ <= 0.0 || v_hi <= 0.0) {
      RadialPiece(0.0, r_, /*cone=*/false, /*map=*/false);  // a plain disk: smooth up to r
    } else {
      const double rho0 = std::max(0.0, tau_ * v_lo - r_);
      const double rho1 = tau_ * v_hi + r_;
      // G's kinks in |d|: tangencies with the arcs |w| = tau V_lo, tau V_hi, and |d| = r.
      Cuts cuts;
      cuts.Add(rho0);
      for (double x : {r_, std::abs(tau_ * v_lo - r_), tau_ * v_lo + r_, std::abs(tau_ * v_hi - r_),
                       std::max(0.0, r_ - tau_ * v_hi)}) {
        if (x > rho0 && x < rho1) cuts.Add(x);
      }
      cuts.Add(rho1);
      cuts.SortUnique();
      for (int k = 0; k + 1 < cuts.n; ++k) {
        // Where G is identically 1 no tangency sits inside the piece: plain Gauss.
        const bool constant = cuts.v[k + 1] <= r_ - tau_ * v_hi;
        RadialPiece(cuts.v[k], cuts.v[k + 1], true, !constant);
      }
    }
    if (grad) *grad = g_;
    return p_;
  }

 private:
  void RadialPiece(double a, double b, bool cone, bool map) {
    if (!(b > a)) return;
    if (map) {
      const GaussRule& rule = CachedGaussRule(NodesFor(kSineStretch * (b - a), spacing_, 6));
      const double c = 0.5 * (a + b);
      const double h = 0.5 * (b - a);
      for (std::size_t i = 0; i < rule.x.size(); ++i) {
        const Mapped m = SineMap(c, h, rule.x[i]);
        Ring(m.y, rule.w[i] * m.dy * m.y, cone);
      }
      return;
    }
    // Smooth inside: sub-pieces of a few node spacings keep the nodes evenly spread (one long
    // Gauss rule would crowd them at the ends).
    const double parts = SubPieces(b - a);
    const double len = (b - a) / parts;
    const GaussRule& rule = CachedGaussRule(NodesFor(len, spacing_, parts == 1 ? 6 : 4));
    // Only the sub-pieces that meet f_Xj's distances from s: the others add nothing.
    const double first = std::max(0.0, std::floor((d_min_ - a) / len) - 1.0);
    const double last = std::min(parts - 1.0, std::ceil((d_max_ - a) / len) + 1.0);
    for (double p = first; p <= last; ++p) {
      const double c = a + (p + 0.5) * len;
      for (std::size_t i = 0; i < rule.x.size(); ++i) {
        const double rho = c + 0.5 * len * rule.x[i];
        Ring(rho, rule.w[i] * 0.5 * len * rho, cone);
      }
    }
  }

  // A double: a piece may be millions of spacings long (a huge radius), which no int holds.
  double SubPieces(double length) const {
    return std::clamp(std::ceil(length / (kMaxPieceSpacings * spacing_)), 1.0, kMaxParts);
  }

  // Where f_Xj(s - d) can be non-zero, in d: the distances [d_min_, d_max_] from s, and the
  // directions within beta_lo_ + [0, beta_width_] (every one when s is among them). False
  // when f_Xj is 0 everywhere.
  bool LocateSupport() {
    if (coef_.Empty()) return false;
    const GridGeometry& g = model_.grid;
    // The spline of coefficients [ix0, ix0 + nx) is 0 outside u in [ix0 - 2, ix0 + nx + 1];
    // one cell more on each side absorbs rounding.
    const double x_lo = g.x0 + (coef_.ix0 - 3.0) * g.cell;
    const double x_hi = g.x0 + (coef_.ix0 + coef_.nx + 2.0) * g.cell;
    const double y_lo = g.y0 + (coef_.iy0 - 3.0) * g.cell;
    const double y_hi = g.y0 + (coef_.iy0 + coef_.ny + 2.0) * g.cell;
    support_lo_ = {x_lo, y_lo};
    support_hi_ = {x_hi, y_hi};
    // d = s - x for x in the support box.
    const Eigen::Vector2d lo(s_.x() - x_hi, s_.y() - y_hi);
    const Eigen::Vector2d hi(s_.x() - x_lo, s_.y() - y_lo);
    const Eigen::Vector2d nearest = Eigen::Vector2d::Zero().cwiseMax(lo).cwiseMin(hi);
    d_min_ = nearest.norm();
    d_max_ = lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).norm();
    beta_width_ = kTwoPi;
    beta_lo_ = 0.0;
    if (d_min_ > 0.0) {
      // s outside the box: its corners span less than pi around the direction of its middle.
      const double mid = std::atan2(0.5 * (lo.y() + hi.y()), 0.5 * (lo.x() + hi.x()));
      double dev_lo = 0.0;
      double dev_hi = 0.0;
      for (const Eigen::Vector2d& c :
           {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
        const double dev = std::remainder(std::atan2(c.y(), c.x()) - mid, kTwoPi);
        dev_lo = std::min(dev_lo, dev);
        dev_hi = std::max(dev_hi, dev);
      }
      constexpr double kAngleSlack = 1e-9;
      beta_lo_ = mid + dev_lo - kAngleSlack;
      beta_width_ = std::min(kTwoPi, dev_hi - dev_lo + 2.0 * kAngleSlack);
    }
    return true;
  }

  // Calls visit(k) for k in [0, count) whose arc [a + k len, a + (k + 1) len] meets the
  // directions of the support (every k when s is among them), in increasing order.
  template <typename Visit>
  void ForArcsInWindow(double a, double len, double count, Visit&& visit) const {
    if (beta_width_ >= kTwoPi) {
      for (double k = 0; k < count; ++k) visit(k);
      return;
    }
    // The window repeats every 2 pi; the arcs span at most 2 pi from a (plus a cone's reach).
    const double start = beta_lo_ + kTwoPi * std::floor((a - beta_lo_) / kTwoPi) - kTwoPi;
    double next = 0.0;  // arcs below this were visited
    for (int shift = 0; shift < 4; ++shift) {
      const double w_lo = start + shift * kTwoPi;
      const double w_hi = w_lo + beta_width_;
      const double first = std::max(next, std::floor((w_lo - a) / len) - 1.0);
      const double last = std::min(count - 1.0, std::ceil((w_hi - a) / len) + 1.0);
      for (double k = first; k <= last; ++k) visit(k);
      next = std::max(next, last + 1.0);
    }
  }

  // One circle |d| = rho of the polar rule, split where G has kinks in the angle of d.
  void Ring(double rho, double weight, bool cone) {
    if (rho < d_min_ || rho > d_max_) return;  // f_Xj is 0 on all of it
    const double th_lo = interval_.heading.low;
    const double width = std::clamp(interval_.heading.high - th_lo, 0.0, kTwoPi);
    double b0, b1;
    const bool beyond = cone && rho > r_;
    const double alpha = beyond ? std::asin(r_ / rho) : 0.0;
    const bool full_circle = !beyond || width + 2.0 * alpha >= kTwoPi;
    if (full_circle) {
      // Full circle, its seam opposite the heading support.
      b0 = th_lo + 0.5 * width + 0.5 * kTwoPi;
      b1 = b0 + kTwoPi;
    } else {
      b0 = th_lo - alpha;
      b1 = th_lo + width + alpha;
    }
    Cuts cuts;
    cuts.Add(b0);
    auto add = [&](double angle) {
      double x = b0 + std::fmod(angle - b0, kTwoPi);
      if (x < b0) x += kTwoPi;
      if (x > b0 && x < b1) cuts.Add(x);
    };
    if (cone) {
      const double edges[2] = {th_lo, th_lo + width};
      const double speeds[2] = {interval_.speed.low, interval_.speed.high};
      for (double e : edges) {
        // Tangency of the sensor circle with a radial edge of the displacement sector.
        if (beyond) {
          add(e - alpha);
          add(e + alpha);
        }
        // The sensor circle passing through a corner of the sector.
        for (double v : speeds) {
          const double cr = tau_ * v;
          if (cr <= 0.0) continue;
          const double cosd = (rho * rho + cr * cr - r_ * r_) / (2.0 * rho * cr);
          if (cosd > -1.0 && cosd < 1.0) {
            const double delta = std::acos(cosd);
            add(e - delta);
            add(e + delta);
          }
        }
      }
    }
    cuts.Add(b1);
    cuts.SortUnique();
    for (int k = 0; k + 1 < cuts.n; ++k) {
      const double a = cuts.v[k];
      const double b = cuts.v[k + 1];
      if (cuts.n == 2 && full_circle) {
        // An uncut ring is periodic and smooth: the trapezoid rule converges geometrically.
        const double n = std::clamp(std::ceil(rho * kTwoPi / spacing_), 8.0, kMaxParts);
        const double step = kTwoPi / n;
        ForArcsInWindow(a, step, n, [&](double i) {
          const double beta = a + (i + 0.5) * step;
          Node(rho * std::cos(beta), rho * std::sin(beta), weight * step, cone);
        });
        continue;
      }
      const double parts = SubPieces(rho * (b - a));
      const double len = (b - a) / parts;
      const GaussRule& rule = CachedGaussRule(NodesFor(rho * len, spacing_, 3));
      ForArcsInWindow(a, len, parts, [&](double p) {
        const double mid = a + (p + 0.5) * len;
        for (std::size_t i = 0; i < rule.x.size(); ++i) {
          const double beta = mid + 0.5 * len * rule.x[i];
          Node(rho * std::cos(beta), rho * std::sin(beta), weight * 0.5 * len * rule.w[i], cone);
        }
      });
    }
  }

  void Node(double dx, double dy, double weight, bool cone) {
    // Outside the support f_Xj is 0 (and far outside the spline's int indices overflow).
    const double x = s_.x() - dx;
    const double y = s_.y() - dy;
    if (!(x >= support_lo_.x() && x <= support_hi_.x() && y >= support_lo_.y() &&
          y <= support_hi_.y())) {
      return;
    }
    const GridGeometry& g = model_.grid;
    const double u = (s_.x() - dx - g.x0) / g.cell;
    const double v = (s_.y() - dy - g.y0) / g.cell;
    const coverage_detail::SplineSample f = coverage_detail::EvalCubicSpline(coef_, u, v);
    if (f.value == 0.0 && f.du == 0.0 && f.dv == 0.0) return;
    const double w = weight * (cone ? cone_(dx, dy) : 1.0);
    if (w == 0.0) return;
    p_ += w * f.value;
    g_.x() += w * f.du / g.cell;
    g_.y() += w * f.dv / g.cell;
  }

  const CoverageModel::Impl& model_;
  const coverage_detail::Box<double>& coef_;
  const ManeuverInterval& interval_;
  double tau_;
  double r_;
  double spacing_;
  coverage_detail::ConeIntegral cone_;
  Eigen::Vector2d s_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d support_lo_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d support_hi_ = Eigen::Vector2d::Zero();
  double d_min_ = 0.0;
  double d_max_ = 0.0;
  double beta_lo_ = 0.0;
  double beta_width_ = kTwoPi;
  double p_ = 0.0;
  Eigen::Vector2d g_ = Eigen::Vector2d::Zero();
};

}  // namespace

double CoverageModel::ExactPd(double t, const Eigen::Vector2d& s, double r,
                              Eigen::Vector2d* grad) const {
  const coverage_detail::IntervalTime at = coverage_detail::LocateTime(impl_->target, t);
  if (!(r > 0.0) || !s.allFinite()) {
    if (grad) grad->setZero();
    return 0.0;
  }
  ExactIntegrator integrator(*impl_, at.j, at.tau, r);
  const double p = integrator.Run(s, grad);
  // A probability: the quadrature's error (~1e-7 of the mass when the disk holds nearly all
  // of it) and the spline's ringing below 0 at the belief's edge are all that can move it out
  // of [0, 1], and there the value returned is constant.
  if (!(p >= 0.0 && p <= 1.0)) {
    if (grad) grad->setZero();
    return std::clamp(p, 0.0, 1.0);
  }
  return p;
}

double CoverageModel::ExactObjective(const std::vector<double>& times,
                                     const NetworkPositions& positions,
                                     const std::vector<double>& radii, NetworkPositions* grad,
                                     std::vector<double>* per_time) const {
  if (positions.size() != times.size()) {
    throw std::invalid_argument("ExactObjective: positions must have one row per time");
  }
  const double inv_k = times.empty() ? 0.0 : 1.0 / static_cast<double>(times.size());
  if (grad) grad->assign(times.size(), {});
  if (per_time) per_time->assign(times.size(), 0.0);
  double j_total = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (positions[k].size() != radii.size()) {
      throw std::invalid_argument("ExactObjective: each row needs one position per radius");
    }
    if (grad) (*grad)[k].assign(radii.size(), Eigen::Vector2d::Zero());
    double sum = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
      Eigen::Vector2d g;
      sum += ExactPd(times[k], positions[k][i], radii[i], grad ? &g : nullptr);
      if (grad) (*grad)[k][i] = inv_k * g;
    }
    if (per_time) (*per_time)[k] = sum;
    j_total += sum;
  }
  return inv_k * j_total;
}

}  // namespace trackcover::sim
