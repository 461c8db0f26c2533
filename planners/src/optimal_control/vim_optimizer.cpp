#include "optimal_control/vim_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>

#include "optimal_control/box_quasi_newton.hpp"

namespace trackcover::planners {
namespace {

Eigen::VectorXd Flatten(const ControlPlan& u) {
  const std::size_t n = u.empty() ? 0 : u[0].size();
  Eigen::VectorXd x(static_cast<Eigen::Index>(2 * n * u.size()));
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i)
      x.segment<2>(static_cast<Eigen::Index>(2 * (k * n + i))) = u[k][i];
  }
  return x;
}

// x <- -u, flattened like Flatten, into x's own storage (an objective's gradient, every call).
void FlattenNegated(const ControlPlan& u, Eigen::VectorXd& x) {
  const std::size_t n = u.empty() ? 0 : u[0].size();
  x.resize(static_cast<Eigen::Index>(2 * n * u.size()));
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i)
      x.segment<2>(static_cast<Eigen::Index>(2 * (k * n + i))) = -u[k][i];
  }
}

void Unflatten(const Eigen::VectorXd& x, ControlPlan& u) {
  const std::size_t n = u.empty() ? 0 : u[0].size();
  for (std::size_t k = 0; k < u.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i)
      u[k][i] = x.segment<2>(static_cast<Eigen::Index>(2 * (k * n + i)));
  }
}

double Dot(const ControlPlan& a, const ControlPlan& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) sum += a[k][i].dot(b[k][i]);
  }
  return sum;
}

// How a round at fixed multipliers ended.
enum class RoundEnd { kConverged, kIterationLimit, kStacked };

// stationarity: K times the projected gradient (first_order_optimality.hpp), NaN where the
// method does not see it.
void Record(VimResult& result, const ProblemValue& value, double control_change,
            double stationarity) {
  result.merit_history.push_back(value.merit);
  result.coverage_history.push_back(value.coverage);
  result.violation_history.push_back(value.max_violation);
  result.control_change_history.push_back(control_change);
  result.stationarity_history.push_back(stationarity);
}

// The absolute stationarity a round may stop at (0: only an exactly stationary point).
double StationarityStop(const ControlProblem& problem, const VimSettings& settings) {
  return settings.stop_on_optimality ? settings.optimality.stationarity / problem.NumSteps() : 0.0;
}

// An accepted iteration: counted, reported, and whether it stacked the sensors (J past the
// bound of separated FoVs while the separation is violated: pairs that start too close may
// overlap while they part, and then J may pass it legitimately).
bool Accepted(VimResult& result, const ProblemValue& value, double rho,
              const VimSettings& settings) {
  ++result.iterations;
  if (settings.progress) {
    settings.progress({result.iterations, value.coverage, value.max_violation, rho});
  }
  return settings.end_stacked_rounds && value.coverage > kSeparatedCoverageBound &&
         value.max_violation > settings.max_violation;
}

// One round at fixed multipliers: the relaxed eq. 23 iteration.
RoundEnd HamiltonianRound(const ControlProblem& problem, const SeparationMultipliers& multipliers,
                          const VimSettings& settings, ControlPlan& u, VimResult& result) {
  const int steps = problem.NumSteps();
  ControlPlan grad, costate_b;
  ProblemValue value = problem.Evaluate(u, multipliers, &grad, &costate_b);
  ++result.evaluations;
  if (ProjectedGradientNorm(u, grad) <= StationarityStop(problem, settings)) {
    return RoundEnd::kConverged;
  }
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    ControlPlan direction = Eq23Control(costate_b, problem.Alpha(), steps);
    double max_step = 0.0;
    for (int k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < u[k].size(); ++i) {
        direction[k][i] -= u[k][i];
        max_step = std::max(max_step, direction[k][i].cwiseAbs().maxCoeff());
      }
    }
    // u* maximises the concave Hamiltonian, so u* - u is an ascent direction; the slope is the
    // Hamiltonian gap, zero exactly at a point that meets the conditions with the bounds.
    const double slope = Dot(grad, direction);
    if (slope <= 1e-12 * std::max(std::abs(value.merit), 1e-300) || max_step == 0.0) {
      return RoundEnd::kConverged;
    }
    double beta = 1.0;
    ControlPlan candidate = u;
    ProblemValue candidate_value;
    bool accepted = false;
    for (; beta >= 1e-7; beta *= 0.5) {
      for (int k = 0; k < steps; ++k) {
        for (std::size_t i = 0; i < u[k].size(); ++i) {
          candidate[k][i] = u[k][i] + beta * direction[k][i];
        }
      }
      candidate_value = problem.Evaluate(candidate, multipliers, &grad, &costate_b);
      ++result.evaluations;
      if (candidate_value.merit >= value.merit + 1e-4 * beta * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) return RoundEnd::kConverged;  // no ascent left here: a stationary point
    const double merit_change =
        std::abs(candidate_value.merit - value.merit) / std::max(std::abs(value.merit), 1e-300);
    u = std::move(candidate);
    value = candidate_value;
    const double stationarity = ProjectedGradientNorm(u, grad);
    Record(result, value, beta * max_step, problem.NumSteps() * stationarity);
    if (Accepted(result, value, multipliers.rho, settings)) return RoundEnd::kStacked;
    if (stationarity <= StationarityStop(problem, settings)) return RoundEnd::kConverged;
    if (merit_change < settings.tolerance_merit && beta * max_step < settings.tolerance_control) {
      return RoundEnd::kConverged;
    }
  }
  return RoundEnd::kIterationLimit;
}

// One round at fixed multipliers: projected L-BFGS on -Phi with the costate gradient.
RoundEnd QuasiNewtonRound(const ControlProblem& problem, const SeparationMultipliers& multipliers,
                          const VimSettings& settings, ControlPlan& u, VimResult& result) {
  ControlPlan grad;
  ProblemValue last;  // of the latest evaluation: the accepted point when on_iteration runs
  const BoxObjective negative_merit = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    Unflatten(x, u);
    last = problem.Evaluate(u, multipliers, g ? &grad : nullptr);
    if (g) FlattenNegated(grad, *g);
    return -last.merit;
  };
  BoxQuasiNewtonSettings qn;
  qn.max_iterations = settings.max_iterations;
  qn.tolerance_f = settings.tolerance_merit;
  qn.tolerance_step = settings.tolerance_control;
  qn.tolerance_stationarity = StationarityStop(problem, settings);
  qn.on_iteration = [&](double change) {
    Record(result, last, change, problem.NumSteps() * ProjectedGradientNorm(u, grad));
    return !Accepted(result, last, multipliers.rho, settings);
  };
  const BoxQuasiNewtonResult solved = MinimiseOnBox(negative_merit, Flatten(u), -1.0, 1.0, qn);
  Unflatten(solved.x, u);
  result.evaluations += solved.evaluations;
  if (solved.stopped) return RoundEnd::kStacked;
  return solved.converged ? RoundEnd::kConverged : RoundEnd::kIterationLimit;
}

// One round at fixed multipliers: the paper's iteration (paper_vim.hpp). It runs its own
// iterations to the end, so it reports progress but is not cut short when the sensors stack.
RoundEnd PaperRound(const ControlProblem& problem, const SeparationMultipliers& multipliers,
                    const VimSettings& settings, ControlPlan& u, VimResult& result) {
  int accepted = 0;
  PaperVimSettings paper = settings.paper;
  paper.stationarity_stop = StationarityStop(problem, settings);
  const PaperRoundResult round = PaperVimRound(
      problem, multipliers, paper, settings.max_iterations, u,
      [&](const ProblemValue& value, double change) {
        // The round's own iterates are not handed out: their stationarity is not seen here.
        Record(result, value, change, std::numeric_limits<double>::quiet_NaN());
        ++accepted;
        if (settings.progress) {
          settings.progress(
              {result.iterations + accepted, value.coverage, value.max_violation, multipliers.rho});
        }
      },
      [] {}, result.iterations);
  result.iterations += round.iterations;
  result.evaluations += round.evaluations;
  return round.converged ? RoundEnd::kConverged : RoundEnd::kIterationLimit;
}

}  // namespace

VimResult RunVimOnce(const ControlProblem& problem, ControlPlan initial,
                     const VimSettings& settings, double give_up_below,
                     const SeparationMultipliers* start_multipliers) {
  VimResult result;
  SeparationMultipliers multipliers;
  multipliers.rho = settings.initial_rho;
  multipliers.margin = settings.margin;
  if (start_multipliers) multipliers = *start_multipliers;
  ControlPlan u = std::move(initial);
  for (auto& row : u) {
    for (Eigen::Vector2d& v : row) v = v.cwiseMax(-1.0).cwiseMin(1.0);
  }
  // Phi at a round's start, its gradient giving the history's stationarity (u is in the box, so
  // this is MeasureFirstOrderOptimality's, without its separation pass).
  ControlPlan point_gradient;
  const auto evaluate_point = [&] {
    const ProblemValue at = problem.Evaluate(u, multipliers, &point_gradient);
    Record(result, at, 0.0, problem.NumSteps() * ProjectedGradientNorm(u, point_gradient));
    return at;
  };
  ProblemValue value = evaluate_point();
  double previous_violation = -1.0;
  for (int round = 0; round < settings.max_rounds; ++round) {
    result.round_starts.push_back(static_cast<int>(result.merit_history.size()) - 1);
    ++result.rounds;
    VimSettings rs = settings;
    if (round > 0) rs.max_iterations = settings.round_iterations;
    RoundEnd end = RoundEnd::kIterationLimit;
    switch (settings.method) {
      case VimMethod::kAdjointLbfgs:
        end = QuasiNewtonRound(problem, multipliers, rs, u, result);
        break;
      case VimMethod::kHamiltonian:
        end = HamiltonianRound(problem, multipliers, rs, u, result);
        break;
      case VimMethod::kPaper:
        end = PaperRound(problem, multipliers, rs, u, result);
        break;
    }
    value = problem.Evaluate(u, multipliers);
    if (round == 0) result.first_round_coverage = value.coverage;
    if (value.max_violation <= settings.max_violation) break;
    // Stacked beyond what separated FoVs hold, or parted below the start: with a restart to go
    // to (a finite give_up_below), this run is not worth finishing.
    const bool can_give_up = give_up_below > -std::numeric_limits<double>::infinity();
    if (can_give_up && end == RoundEnd::kStacked) break;
    if (round > 0 && value.coverage < give_up_below) break;
    // Separation still violated: move the multipliers, and raise the weight if the sensors
    // stacked or progress is slow.
    if (end == RoundEnd::kStacked || previous_violation < 0.0 ||
        value.max_violation > 0.25 * previous_violation) {
      multipliers.rho *= 10.0;
    }
    previous_violation = value.max_violation;
    problem.UpdateMultipliers(u, multipliers);
    value = evaluate_point();
  }
  // The test at the end, at the multipliers the plan was last optimised or updated with.
  result.optimality = MeasureFirstOrderOptimality(problem, u, multipliers);
  result.converged = result.optimality.Met(settings.optimality);
  result.controls = std::move(u);
  result.value = value;
  result.multipliers = std::move(multipliers);
  return result;
}

bool RanksAbove(const ProblemValue& run, const ProblemValue& other, const ProblemValue& start,
                double max_violation) {
  const auto rank = [&](const ProblemValue& v) {
    const bool separated = v.max_violation <= max_violation;
    const bool no_worse = v.coverage >= start.coverage &&
                          v.max_violation <= std::max(start.max_violation, max_violation);
    return std::tuple(no_worse, separated, v.coverage);
  };
  return rank(run) > rank(other);
}

namespace {

// The account of `before` then `after` (histories one after the other, counts summed) on the
// plan and value of `kept`, one of the two.
VimResult Joined(const VimResult& before, const VimResult& after, const VimResult& kept) {
  VimResult joined = kept;
  joined.iterations = before.iterations + after.iterations;
  joined.rounds = before.rounds + after.rounds;
  joined.evaluations = before.evaluations + after.evaluations;
  joined.restarted = before.restarted || after.restarted;
  const auto join = [](std::vector<double> first, const std::vector<double>& second) {
    first.insert(first.end(), second.begin(), second.end());
    return first;
  };
  joined.merit_history = join(before.merit_history, after.merit_history);
  joined.coverage_history = join(before.coverage_history, after.coverage_history);
  joined.violation_history = join(before.violation_history, after.violation_history);
  joined.control_change_history = join(before.control_change_history, after.control_change_history);
  joined.stationarity_history = join(before.stationarity_history, after.stationarity_history);
  joined.round_starts = before.round_starts;
  for (const int round_start : after.round_starts) {
    joined.round_starts.push_back(round_start + static_cast<int>(before.merit_history.size()));
  }
  return joined;
}

// `settings` for a run that follows runs of `iterations` iterations: its progress counts on.
VimSettings Continuing(const VimSettings& settings, int iterations) {
  VimSettings next = settings;
  if (settings.progress) {
    next.progress = [report = settings.progress, iterations](VimProgress progress) {
      progress.iterations += iterations;
      report(progress);
    };
  }
  return next;
}

// RunVimOnce, and the restart described at VimSettings::restart_rho, on one time grid.
VimResult RunVimOneLevel(const ControlProblem& problem, ControlPlan initial,
                         const VimSettings& settings) {
  if (!settings.coverage_first && settings.restart_rho > 0.0) {
    VimSettings apart = settings;
    apart.initial_rho = settings.restart_rho;
    return RunVimOnce(problem, std::move(initial), apart);
  }
  const ProblemValue start = problem.Evaluate(initial, SeparationMultipliers{});
  VimResult result = RunVimOnce(
      problem, initial, settings,
      settings.restart_rho > 0.0 ? start.coverage : -std::numeric_limits<double>::infinity());
  const bool separated = result.value.max_violation <= settings.max_violation;
  const bool kept_coverage =
      result.value.coverage >= (1.0 - settings.restart_loss) * result.first_round_coverage;
  if (settings.restart_rho <= 0.0 ||
      (separated && result.value.coverage >= start.coverage && kept_coverage)) {
    return result;
  }
  // Coverage first stacked the sensors where parting them costs more than it won (many sensors
  // for the belief's mass), or parting them threw them off the mass: start again with the
  // sensors kept apart from the first iteration.
  VimSettings apart = Continuing(settings, result.iterations);
  apart.initial_rho = settings.restart_rho;
  const VimResult restarted = RunVimOnce(problem, std::move(initial), apart);
  const bool take_restart =
      RanksAbove(restarted.value, result.value, start, settings.max_violation);
  VimResult joined = Joined(result, restarted, take_restart ? restarted : result);
  joined.restarted = true;
  return joined;
}

}  // namespace

VimResult RunVim(const ControlProblem& problem, ControlPlan initial, const VimSettings& settings) {
  if (settings.threads > 1) {
    ControlProblem split = problem;  // the same problem, its evaluations split over threads
    split.SplitEvaluations(std::make_shared<WorkSplit>(settings.threads));
    VimSettings split_settings = settings;
    split_settings.threads = 1;
    return RunVim(split, std::move(initial), split_settings);
  }
  const int steps = problem.NumSteps();
  const int factor = settings.coarse_steps > 0 && steps % settings.coarse_steps == 0
                         ? steps / settings.coarse_steps
                         : 1;
  if (!problem.CanCoarsen(factor)) return RunVimOneLevel(problem, std::move(initial), settings);
  const ControlProblem coarse = problem.Coarsened(factor);
  const int n = problem.NumVehicles();
  // The start's block means, the coarse solution, then each of its controls held `factor` times.
  const VimResult coarse_result = RunVimOneLevel(coarse, BlockMeans(initial, factor), settings);
  ControlPlan held = Repeated(coarse_result.controls, factor, steps);
  // Same separation rows in both problems: the multipliers carry over as they are.
  // The refinement's first round costs n K per iteration: a fixed budget gives every size about
  // the same time, and small networks, whose iterations are cheap, more of them.
  VimSettings refine = Continuing(settings, coarse_result.iterations);
  refine.paper.first_iteration = settings.paper.first_iteration + coarse_result.iterations;
  refine.max_iterations = static_cast<int>(
      std::clamp(settings.refine_budget / (static_cast<double>(n) * steps), 1.0, 1e6));
  VimResult refined = RunVimOnce(problem, held, refine, -std::numeric_limits<double>::infinity(),
                                 &coarse_result.multipliers);
  // A refinement that ends below the held coarse plan (in J, or in separation) gives it back.
  VimResult held_result;
  held_result.controls = std::move(held);
  held_result.value = problem.Evaluate(held_result.controls, SeparationMultipliers{});
  held_result.multipliers = coarse_result.multipliers;
  held_result.optimality =
      MeasureFirstOrderOptimality(problem, held_result.controls, held_result.multipliers);
  held_result.converged = held_result.optimality.Met(settings.optimality);
  const bool keep_refined =
      !RanksAbove(held_result.value, refined.value, held_result.value, settings.max_violation);
  VimResult joined = Joined(coarse_result, refined, keep_refined ? refined : held_result);
  joined.levels = 2;
  return joined;
}

}  // namespace trackcover::planners
