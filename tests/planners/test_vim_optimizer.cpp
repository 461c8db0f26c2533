// White-box tests of the solvers of the optimal-control core: the box quasi-Newton method
// against the optimality conditions of a convex problem, and RunVim (vim_optimizer.hpp): which
// run it keeps, monotone merit within a round on both levels, the same bits on one thread and
// on two. The ControlProblem they run on is tested in test_control_problem.cpp.
#include <Eigen/Cholesky>
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <utility>

#include "control_problem_support.hpp"
#include "optimal_control/box_quasi_newton.hpp"
#include "optimal_control/control_problem.hpp"
#include "optimal_control/vim_optimizer.hpp"
#include "planner_test_support.hpp"
#include "trackcover/planners/context.hpp"

using namespace trackcover;
using planners::testing::HuddleScenario;
using planners::testing::InitialStates;

namespace {

// Four sensors of r = 5 m, `distance` m east, west, north and south of the mean (100, 100) m
// of a target that barely moves (at most 0.05 m/s; variance `variance` m^2), over `horizon` s.
sim::Scenario FourAroundStillTarget(double variance, double horizon, double distance,
                                    double speed) {
  sim::Scenario scenario =
      planners::testing::StillTargetScenario({100.0, 100.0}, variance, 0.05, horizon);
  planners::testing::AddSensors(
      scenario,
      {Eigen::Vector2d(100 + distance, 100), Eigen::Vector2d(100 - distance, 100),
       Eigen::Vector2d(100, 100 + distance), Eigen::Vector2d(100, 100 - distance)},
      5.0, speed);
  return scenario;
}

// The control problem of `scenario` on its own world steps (alpha 1e-4, separation at each),
// and the plan that holds every sensor still.
struct WorldStepProblem {
  explicit WorldStepProblem(sim::Scenario s)
      : scenario(std::move(s)),
        steps(scenario.NumSteps()),
        context(scenario),
        problem(context, scenario, InitialStates(scenario), steps, 0, steps, 1e-4, 1),
        zero(steps, std::vector<Eigen::Vector2d>(scenario.NumSensors(), Eigen::Vector2d::Zero())) {}
  sim::Scenario scenario;
  int steps;
  planners::PlanningContext context;
  planners::ControlProblem problem;
  planners::ControlPlan zero;
};

}  // namespace

TEST_CASE("the box quasi-Newton solver meets the optimality conditions of a convex problem",
          "[control]") {
  // f = 1/2 x^T Q x - b^T x with Q = L^T L, L the lower-triangular matrix of ones: the
  // cumulative-sum structure of a control problem, condition number ~ n^2. Unique minimiser,
  // certified by a zero projected gradient x - clamp(x - grad f).
  const int n = 60;
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r) lower.row(r).head(r + 1).setOnes();
  const Eigen::MatrixXd q = lower.transpose() * lower / n;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 3.0);
  Eigen::VectorXd b(n);
  for (int j = 0; j < n; ++j) b[j] = normal(rng);
  const planners::BoxObjective f = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) *g = q * x - b;
    return 0.5 * x.dot(q * x) - b.dot(x);
  };
  planners::BoxQuasiNewtonSettings settings;
  settings.max_iterations = 2000;
  settings.tolerance_f = 1e-15;
  settings.tolerance_step = 1e-12;
  const planners::BoxQuasiNewtonResult r =
      planners::MinimiseOnBox(f, Eigen::VectorXd::Zero(n), -1.0, 1.0, settings);
  Eigen::VectorXd g;
  f(r.x, &g);
  const Eigen::VectorXd projected = r.x - (r.x - g).cwiseMax(-1.0).cwiseMin(1.0);
  INFO("iterations " << r.iterations << ", projected gradient " << projected.cwiseAbs().maxCoeff());
  CHECK(projected.cwiseAbs().maxCoeff() < 1e-6);
  CHECK(r.x.cwiseAbs().maxCoeff() <= 1.0);
  // Some bounds are active, so this is not the unconstrained solution.
  const Eigen::VectorXd free_solution = q.ldlt().solve(b);
  CHECK(free_solution.cwiseAbs().maxCoeff() > 1.0);
  for (std::size_t j = 1; j < r.history.size(); ++j) CHECK(r.history[j] <= r.history[j - 1]);
}

TEST_CASE("vim keeps the run that is no worse than its start, then the separated one", "[vim]") {
  const auto value = [](double coverage, double violation) {
    planners::ProblemValue v;
    v.coverage = coverage;
    v.max_violation = violation;
    return v;
  };
  constexpr double kTolerance = 1e-3;
  // n = 200 on paper_fig5: greedy's transits cross (100 m^2); the coverage-first run parts the
  // sensors but ends below the start, the restart keeps more J and cuts the overlap to 3.7 m^2.
  const planners::ProblemValue crossing_start = value(0.37, 100.0);
  CHECK(planners::RanksAbove(value(0.50, 3.7), value(0.26, 0.0), crossing_start, kTolerance));
  CHECK_FALSE(planners::RanksAbove(value(0.26, 0.0), value(0.50, 3.7), crossing_start, kTolerance));
  // A separated start: an overlapping run is worse than it, so the separated one wins even
  // below the start (and the planner then flies the start).
  const planners::ProblemValue apart_start = value(0.37, 0.0);
  CHECK(planners::RanksAbove(value(0.26, 0.0), value(0.50, 3.7), apart_start, kTolerance));
  // Both no worse and both separated: the higher J.
  CHECK(planners::RanksAbove(value(0.45, 0.0), value(0.40, 0.0), apart_start, kTolerance));
  CHECK_FALSE(planners::RanksAbove(value(0.40, 0.0), value(0.45, 0.0), apart_start, kTolerance));
  // Within the tolerance counts as separated.
  CHECK(planners::RanksAbove(value(0.40, 5e-4), value(0.39, 0.0), apart_start, kTolerance));
}

TEST_CASE("coarse-to-fine vim never lowers the merit within a round, on either level", "[vim]") {
  const sim::Scenario scenario = HuddleScenario();
  const planners::PlanningContext context(scenario);
  const planners::ControlProblem problem(context, scenario, InitialStates(scenario), 12, 0, 12,
                                         1e-4, 1);
  planners::VimSettings settings;
  settings.coarse_steps = 4;
  const planners::ControlPlan zero(12, std::vector<Eigen::Vector2d>(3, Eigen::Vector2d::Zero()));
  const planners::VimResult result = planners::RunVim(problem, zero, settings);
  REQUIRE(result.levels == 2);
  REQUIRE(result.rounds >= 2);
  REQUIRE(static_cast<int>(result.round_starts.size()) == result.rounds);
  const auto& merit = result.merit_history;
  for (std::size_t r = 0; r < result.round_starts.size(); ++r) {
    const std::size_t first = result.round_starts[r];
    const std::size_t end =
        r + 1 < result.round_starts.size() ? result.round_starts[r + 1] : merit.size();
    for (std::size_t j = first + 1; j < end; ++j) {
      INFO("round " << r << " record " << j);
      CHECK(merit[j] >= merit[j - 1]);
    }
  }
  // The starts overlap (10 m FoVs 6-10 m apart): the plan parts them.
  REQUIRE(problem.MaxViolation(zero) > 1.0);
  CHECK(result.value.max_violation <= settings.max_violation);
  for (const auto& row : result.controls) {
    for (const auto& u : row) CHECK(u.cwiseAbs().maxCoeff() <= 1.0);
  }
}

TEST_CASE("vim plans the same bits on one thread and on two", "[vim]") {
  // One sensor 12 m from a still target's mean: the first run suffices. Four around it stack
  // on the mean first and need the restart. Every evaluation of both is split over two threads
  // (ControlProblem::SplitEvaluations), whose sums add up in the one-thread order.
  const bool needs_restart = GENERATE(false, true);
  sim::Scenario scenario = planners::testing::StillTargetScenario({100.0, 100.0}, 4.0, 0.05, 10.0);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(88, 100), Eigen::Vector2d(112, 100),
                                   Eigen::Vector2d(100, 88), Eigen::Vector2d(100, 112)}) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(5.0);
    sensor.initial_position = p;
    scenario.sensors.push_back(sensor);
    if (!needs_restart) break;
  }
  const int steps = scenario.NumSteps();
  const planners::PlanningContext context(scenario);
  const planners::ControlProblem problem(context, scenario, InitialStates(scenario), steps, 0,
                                         steps, 1e-4, 1);
  const planners::ControlPlan zero(
      steps, std::vector<Eigen::Vector2d>(scenario.NumSensors(), Eigen::Vector2d::Zero()));
  planners::VimSettings settings;
  settings.coarse_steps = steps / 2;  // both levels
  const planners::VimResult one = planners::RunVim(problem, zero, settings);
  settings.threads = 2;
  const planners::VimResult two = planners::RunVim(problem, zero, settings);
  REQUIRE(one.levels == 2);
  CHECK(one.restarted == needs_restart);
  CHECK(two.restarted == needs_restart);
  CHECK(two.controls == one.controls);
  CHECK(two.merit_history == one.merit_history);
  CHECK(two.violation_history == one.violation_history);
  CHECK(two.iterations == one.iterations);
  CHECK(two.evaluations == one.evaluations);
  CHECK(two.value.merit == one.value.merit);
}

TEST_CASE("without coverage first, vim runs only the restart's run, to the same plan", "[vim]") {
  // Four sensors 12 m around a still target stack on its mean under coverage first, and the
  // restart (sensors apart at restart_rho) is the run kept. With coverage_first off (the vim
  // planner's rule from kKeepApartSensors sensors on) that run is the only one: the same plan
  // and value, without the first run's iterations.
  const WorldStepProblem four(FourAroundStillTarget(4.0, 10.0, 12.0, 5.0));
  planners::VimSettings settings;
  settings.coarse_steps = four.steps / 2;  // both levels
  const planners::VimResult both = planners::RunVim(four.problem, four.zero, settings);
  settings.coverage_first = false;
  const planners::VimResult apart = planners::RunVim(four.problem, four.zero, settings);
  REQUIRE(both.restarted);
  CHECK_FALSE(apart.restarted);
  CHECK(apart.controls == both.controls);
  CHECK(apart.value.merit == both.value.merit);
  CHECK(apart.iterations < both.iterations);
  CHECK(apart.value.max_violation <= settings.max_violation);
}

TEST_CASE("sensors stacked past J = 1 raise the weight, or end a run that can restart", "[vim]") {
  // Four sensors 8 m around a still target's mean, its mass within a FoV, apart at the start.
  // At a weight too small to keep them apart they crowd onto the mean, each P_d near 1, until J
  // passes 1, which FoVs that do not overlap cannot hold. The round ends there: a run with a
  // restart to go to ends with it; one without raises the weight until the sensors part, and
  // ends at J <= 1.
  const WorldStepProblem four(FourAroundStillTarget(1.0, 2.0, 8.0, 8.0));
  const planners::ControlProblem& problem = four.problem;
  const planners::ControlPlan& zero = four.zero;
  REQUIRE(problem.MaxViolation(zero) == 0.0);
  REQUIRE(problem.Evaluate(zero, planners::SeparationMultipliers{}).coverage < 1.0);
  planners::VimSettings settings;
  settings.initial_rho = 1e-7;
  settings.max_rounds = 20;
  const planners::VimResult given_up = planners::RunVimOnce(problem, zero, settings, 0.0);
  CHECK(given_up.rounds == 1);
  CHECK(given_up.iterations < settings.max_iterations);
  CHECK(given_up.value.coverage > planners::kSeparatedCoverageBound);
  const planners::VimResult parted = planners::RunVimOnce(problem, zero, settings);
  INFO("rho " << parted.multipliers.rho << ", J " << parted.value.coverage);
  CHECK(parted.multipliers.rho >= 1e4 * settings.initial_rho);
  CHECK(parted.value.max_violation <= settings.max_violation);
  CHECK(parted.value.coverage <= planners::kSeparatedCoverageBound);
  // Each accepted iterate above the bound ends its round (the next record starts the next).
  const auto starts_round = [&](std::size_t j) {
    return std::find(parted.round_starts.begin(), parted.round_starts.end(), static_cast<int>(j)) !=
           parted.round_starts.end();
  };
  for (std::size_t j = 0; j + 1 < parted.coverage_history.size(); ++j) {
    if (parted.coverage_history[j] <= planners::kSeparatedCoverageBound || starts_round(j)) {
      continue;
    }
    const bool ends_round = starts_round(j + 1);
    INFO("record " << j);
    CHECK(ends_round);
  }
}
