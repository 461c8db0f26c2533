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
    const int parts = SubPieces(b - a);
    const double len = (b - a) / parts;
    const GaussRule& rule = CachedGaussRule(NodesFor(len, spacing_, parts == 1 ? 6 : 4));
    for (int p = 0; p < parts; ++p) {
      const double c = a + (p + 0.5) * len;
      for (std::size_t i = 0; i < rule.x.size(); ++i) {
        const double rho = c + 0.5 * len * rule.x[i];
        Ring(rho, rule.w[i] * 0.5 * len * rho, cone);
      }
    }
  }

  int SubPieces(double length) const {
    return std::max(1, static_cast<int>(std::ceil(length / (kMaxPieceSpacings * spacing_))));
  }

  // One circle |d| = rho of the polar rule, split where G has kinks in the angle of d.
  void Ring(double rho, double weight, bool cone) {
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
        const int n = std::max(8, static_cast<int>(std::ceil(rho * kTwoPi / spacing_)));
        const double step = kTwoPi / n;
        for (int i = 0; i < n; ++i) {
          const double beta = a + (i + 0.5) * step;
          Node(rho * std::cos(beta), rho * std::sin(beta), weight * step, cone);
        }
        continue;
      }
      const int parts = SubPieces(rho * (b - a));
      const double len = (b - a) / parts;
      const GaussRule& rule = CachedGaussRule(NodesFor(rho * len, spacing_, 3));
      for (int p = 0; p < parts; ++p) {
        const double mid = a + (p + 0.5) * len;
        for (std::size_t i = 0; i < rule.x.size(); ++i) {
          const double beta = mid + 0.5 * len * rule.x[i];
          Node(rho * std::cos(beta), rho * std::sin(beta), weight * 0.5 * len * rule.w[i], cone);
        }
      }
    }
  }

  void Node(double dx, double dy, double weight, bool cone) {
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
  return integrator.Run(s, grad);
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
