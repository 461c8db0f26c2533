#include "optimal_control/box_quasi_newton.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace trackcover::planners {
namespace {

struct Correction {
  Eigen::VectorXd s, y;
  double rho;  // 1 / (y.s)
};

// One pass of the two-loop recursion: q <- (q + c v) masked to the free variables, returning
// next . q (the following pass's product, or 0 without `next`). The two loops read every
// correction vector twice whatever the order; fusing the mask and the next dot product into the
// update keeps the passes over q to one per correction (q and the vectors exceed L2 at n K of
// 10^4 and more, so passes, not flops, are the cost).
double MaskedUpdate(Eigen::VectorXd& q, double c, const Eigen::VectorXd& v,
                    const Eigen::VectorXd& mask, const Eigen::VectorXd* next) {
  double* qd = q.data();
  const double* vd = v.data();
  const double* md = mask.data();
  const Eigen::Index size = q.size();
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Index e = 0;
  if (next) {
    const double* nd = next->data();
    for (; e + 4 <= size; e += 4) {
      for (int lane = 0; lane < 4; ++lane) {
        qd[e + lane] = (qd[e + lane] + c * vd[e + lane]) * md[e + lane];
        sum[lane] += nd[e + lane] * qd[e + lane];
      }
    }
    for (; e < size; ++e) {
      qd[e] = (qd[e] + c * vd[e]) * md[e];
      sum[0] += nd[e] * qd[e];
    }
  } else {
    for (; e < size; ++e) qd[e] = (qd[e] + c * vd[e]) * md[e];
  }
  return (sum[0] + sum[1]) + (sum[2] + sum[3]);
}

// The L-BFGS two-loop product -H q on the free variables only (mask: 1 free, 0 held).
Eigen::VectorXd Direction(const std::deque<Correction>& memory, const Eigen::VectorXd& q_free,
                          const Eigen::VectorXd& mask) {
  Eigen::VectorXd q = q_free;
  const std::size_t m = memory.size();
  std::vector<double> a(m);
  double dot = memory[m - 1].s.dot(q);
  for (std::size_t j = m; j-- > 0;) {
    a[j] = memory[j].rho * dot;
    dot = MaskedUpdate(q, -a[j], memory[j].y, mask, j > 0 ? &memory[j - 1].s : &memory[0].y);
  }
  const Correction& newest = memory.back();
  const double scale = newest.s.dot(newest.y) / newest.y.squaredNorm();
  q *= scale;
  dot *= scale;  // y_0 . q after the scaling
  for (std::size_t j = 0; j < m; ++j) {
    const double b = memory[j].rho * dot;
    dot = MaskedUpdate(q, a[j] - b, memory[j].s, mask, j + 1 < m ? &memory[j + 1].y : nullptr);
  }
  return -q;
}

}  // namespace

BoxQuasiNewtonResult MinimiseOnBox(const BoxObjective& f, Eigen::VectorXd x0, double lower,
                                   double upper, const BoxQuasiNewtonSettings& settings) {
  BoxQuasiNewtonResult result;
  Eigen::VectorXd x = x0.cwiseMax(lower).cwiseMin(upper);
  Eigen::VectorXd g(x.size());
  double fx = f(x, &g);
  ++result.evaluations;
  result.history.push_back(fx);
  std::deque<Correction> memory;
  int quiet_iterations = 0;
  Eigen::VectorXd g_new(x.size());
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    const Eigen::VectorXd projected_step = (x - g).cwiseMax(lower).cwiseMin(upper) - x;
    const double stationarity = projected_step.cwiseAbs().maxCoeff();
    if (stationarity <= settings.tolerance_stationarity) {
      result.converged = true;
      break;
    }
    // Bertsekas' binding set: at (or within eps of) a bound, pushed outward.
    const double eps = std::min(1e-3 * (upper - lower), stationarity);
    const Eigen::Array<bool, Eigen::Dynamic, 1> free =
        !(((x.array() <= lower + eps) && (g.array() > 0.0)) ||
          ((x.array() >= upper - eps) && (g.array() < 0.0)));
    const Eigen::VectorXd g_free = free.select(g, 0.0);
    Eigen::VectorXd d;
    bool steepest = false;
    if (!memory.empty()) d = Direction(memory, g_free, free.cast<double>().matrix());
    if (memory.empty() || g_free.dot(d) >= 0.0) {
      steepest = true;
      // No curvature yet (or it lost descent): a steepest step that moves one variable by the
      // box's width, which the search then shortens.
      memory.clear();
      d = -g_free * ((upper - lower) / std::max(g_free.cwiseAbs().maxCoeff(), 1e-300));
    }
    // Binding variables never move; a zero direction there means only they could improve.
    if (d.cwiseAbs().maxCoeff() == 0.0) {
      d = projected_step;
    }
    double t = 1.0;
    bool accepted = false;
    Eigen::VectorXd x_new;
    double f_new = fx;
    for (int backtrack = 0; backtrack < 40; ++backtrack, t *= 0.5) {
      x_new = (x + t * d).cwiseMax(lower).cwiseMin(upper);
      const double decrease = g.dot(x_new - x);
      if (decrease >= 0.0) continue;
      f_new = f(x_new, &g_new);  // the gradient costs little beside f and is kept if accepted
      ++result.evaluations;
      if (f_new <= fx + 1e-4 * decrease) {
        accepted = true;
        break;
      }
    }
    if (accepted && steepest) {
      // A steepest step spans the box and can jump past a nearer, better point to a flat
      // region that still passes Armijo (an augmented Lagrangian's weight rising under stacked
      // sensors throws them off the mass): keep halving while the merit improves.
      bool last_is_accepted = true;
      for (int halving = 0; halving < 40; ++halving) {
        const Eigen::VectorXd x_half = (x + 0.5 * t * d).cwiseMax(lower).cwiseMin(upper);
        Eigen::VectorXd g_half(x.size());
        const double f_half = f(x_half, &g_half);
        ++result.evaluations;
        if (!(f_half < f_new)) {
          last_is_accepted = false;
          break;
        }
        t *= 0.5;
        x_new = x_half;
        g_new = std::move(g_half);
        f_new = f_half;
      }
      // Callers read the latest evaluation as the accepted point's.
      if (!last_is_accepted) {
        f_new = f(x_new, &g_new);
        ++result.evaluations;
      }
    }
    if (!accepted) {
      if (!memory.empty()) {
        memory.clear();  // retry from a steepest step before calling it stationary
        continue;
      }
      result.converged = true;
      break;
    }
    ++result.iterations;
    Correction c{x_new - x, g_new - g, 0.0};
    const double sy = c.s.dot(c.y);
    // Curvature condition: f is not convex, so pairs that would break H's positivity are
    // skipped rather than damped.
    if (sy > 1e-10 * c.s.norm() * c.y.norm()) {
      c.rho = 1.0 / sy;
      memory.push_back(std::move(c));
      if (static_cast<int>(memory.size()) > settings.memory) memory.pop_front();
    }
    const double change = std::abs(f_new - fx) / std::max(std::abs(fx), 1e-300);
    const double moved = (x_new - x).cwiseAbs().maxCoeff();
    x = std::move(x_new);
    g = g_new;
    fx = f_new;
    result.history.push_back(fx);
    if (settings.on_iteration && !settings.on_iteration(moved)) {
      result.stopped = true;
      break;
    }
    quiet_iterations = change < settings.tolerance_f ? quiet_iterations + 1 : 0;
    if (quiet_iterations >= 3 || moved < settings.tolerance_step) {
      result.converged = true;
      break;
    }
  }
  result.x = std::move(x);
  result.f = fx;
  return result;
}

}  // namespace trackcover::planners
