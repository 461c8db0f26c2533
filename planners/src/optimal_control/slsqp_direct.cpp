#include "optimal_control/slsqp_direct.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>

namespace trackcover::planners {
namespace {

// x[2 (k n + i) + c] = u_k[i][c].
ControlPlan ToPlan(const double* x, int steps, int n) {
  ControlPlan u(steps, std::vector<Eigen::Vector2d>(n));
  for (int k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) u[k][i] = {x[2 * (k * n + i)], x[2 * (k * n + i) + 1]};
  }
  return u;
}

// What the callbacks see: NLopt hands them a void*.
struct SlsqpData {
  const ControlProblem* problem;
  const std::vector<PairStep>* pairs;
  double objective_scale;
  ControlPlan grad;  // Evaluate's buffer, reused
};

double SlsqpObjective(unsigned size, const double* x, double* grad, void* data) {
  auto& d = *static_cast<SlsqpData*>(data);
  const int steps = d.problem->NumSteps();
  const int n = d.problem->NumVehicles();
  const ControlPlan u = ToPlan(x, steps, n);
  const ProblemValue value =
      d.problem->Evaluate(u, SeparationMultipliers{}, grad ? &d.grad : nullptr);
  if (grad) {
    std::fill(grad, grad + size, 0.0);
    for (int k = 0; k < steps; ++k) {
      for (int i = 0; i < n; ++i) {
        grad[2 * (k * n + i)] = d.objective_scale * d.grad[k][i].x();
        grad[2 * (k * n + i) + 1] = d.objective_scale * d.grad[k][i].y();
      }
    }
  }
  return d.objective_scale * value.merit;
}

// c = (R - ||s_i - s_l||) / R <= 0 per pair-step, R the distance it must keep there
// (ControlProblem::Required), the feasible set of eq. 16's c_il <= 0. In distance, not squared
// distance: eq. 16's gradient vanishes as two sensors meet, and from stacked sensors (where a
// first round without the pair leaves them) SLSQP's linearised constraint could not part them.
// Its gradient through the rollout: the position at separation time j of interval k is
// C (A_j s_k + B_j u_k), s_k = A_d s_{k-1} + B_d u_{k-1}.
void SlsqpSeparation(unsigned count, double* result, unsigned size, const double* x, double* grad,
                     void* data) {
  auto& d = *static_cast<SlsqpData*>(data);
  const ControlProblem& problem = *d.problem;
  const int n = problem.NumVehicles();
  const int h = problem.SeparationSubsteps();
  const sim::NetworkPositions fine = problem.FineRollout(ToPlan(x, problem.NumSteps(), n));
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(count) * size, 0.0);
  for (unsigned c = 0; c < count; ++c) {
    const PairStep& p = (*d.pairs)[c];
    const int m = p.k * h + p.j;
    const double required = problem.Required(m, p.i, p.l);
    const Eigen::Vector2d diff = fine[m][p.i] - fine[m][p.l];
    const double distance = diff.norm();
    result[c] = (required - distance) / required;
    if (!grad) continue;
    // Sensors at one point part along a fixed direction per pair, as the penalty's do.
    const double angle = 2.399963229728653 * static_cast<double>(p.i * n + p.l);
    const Eigen::Vector2d unit = distance > 1e-9
                                     ? Eigen::Vector2d(diff / distance)
                                     : Eigen::Vector2d(std::cos(angle), std::sin(angle));
    double* row = grad + static_cast<std::size_t>(c) * size;
    for (const auto& [vehicle, sign] : {std::pair{p.i, -1.0}, std::pair{p.l, 1.0}}) {
      const Eigen::RowVector2d dc = sign * unit.transpose() / required;  // dc / d position
      const sim::DiscreteDynamics& inner = problem.PartialDynamics(vehicle, p.j);
      const sim::DiscreteDynamics& step = problem.Dynamics(vehicle);
      const Eigen::RowVector2d own = dc * inner.bd.topRows<2>();
      row[2 * (p.k * n + vehicle)] += own.x();
      row[2 * (p.k * n + vehicle) + 1] += own.y();
      Eigen::RowVectorXd via_state = dc * inner.ad.topRows<2>();  // dc / ds_k
      for (int k = p.k - 1; k >= 0; --k) {
        const Eigen::RowVector2d earlier = via_state * step.bd;
        row[2 * (k * n + vehicle)] += earlier.x();
        row[2 * (k * n + vehicle) + 1] += earlier.y();
        via_state = via_state * step.ad;
      }
    }
  }
}

}  // namespace

DirectResult SolveDirectSlsqp(const ControlProblem& problem, const ControlPlan& initial,
                              const DirectSettings& settings) {
  return SolveByConstraintGeneration(
      problem, initial, settings,
      [&](const ControlPlan& guess, const std::vector<PairStep>& pairs, double seconds,
          double objective_scale) {
        const int steps = problem.NumSteps();
        const int n = problem.NumVehicles();
        const unsigned size = static_cast<unsigned>(2 * steps * n);
        std::vector<double> x(size);
        for (int k = 0; k < steps; ++k) {
          for (int i = 0; i < n; ++i) {
            x[2 * (k * n + i)] = std::clamp(guess[k][i].x(), -1.0, 1.0);
            x[2 * (k * n + i) + 1] = std::clamp(guess[k][i].y(), -1.0, 1.0);
          }
        }
        SlsqpData data{&problem, &pairs, objective_scale, {}};
        nlopt::opt opt(nlopt::LD_SLSQP, size);
        opt.set_lower_bounds(-1.0);
        opt.set_upper_bounds(1.0);
        opt.set_max_objective(SlsqpObjective, &data);
        if (!pairs.empty()) {
          opt.add_inequality_mconstraint(SlsqpSeparation, &data,
                                         std::vector<double>(pairs.size(), 1e-8));
        }
        opt.set_ftol_rel(settings.tolerance);
        opt.set_maxeval(settings.max_iterations);
        opt.set_maxtime(seconds);
        DirectRound round;
        double value = 0.0;
        try {
          const nlopt::result result = opt.optimize(x, value);
          round.status = nlopt_result_to_string(static_cast<nlopt_result>(result));
          round.solved = result == nlopt::SUCCESS || result == nlopt::FTOL_REACHED ||
                         result == nlopt::XTOL_REACHED;
        } catch (const nlopt::roundoff_limited&) {
          // x holds the best point found; SLSQP ends so when its line search stalls.
          round.status = nlopt_result_to_string(NLOPT_ROUNDOFF_LIMITED);
        } catch (const std::runtime_error& e) {
          round.status = std::string(nlopt_result_to_string(NLOPT_FAILURE)) + ": " + e.what();
        }
        round.iterations = opt.get_numevals();
        round.controls = ToPlan(x.data(), steps, n);
        return round;
      });
}

}  // namespace trackcover::planners
