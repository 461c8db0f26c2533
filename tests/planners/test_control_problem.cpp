// White-box tests of the optimal-control core: the costate gradient (with separation times
// inside the control intervals) against finite differences, and the box quasi-Newton solver
// against the optimality conditions of a convex problem.
#include <Eigen/Cholesky>
#include <array>
#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "box_quasi_newton.hpp"
#include "control_problem.hpp"
#include "planner_test_support.hpp"
#include "trackcover/planners/context.hpp"
#include "vim_optimizer.hpp"

using namespace trackcover;

namespace {

// Three sensors within reach of one another, far (>= 60 sigma) from a still target, so P_d is
// exactly zero and Phi is the smooth control cost and separation penalty alone.
sim::Scenario CrowdedScenario(const sim::VehicleDynamics& dynamics) {
  sim::Scenario s = planners::testing::StillTargetScenario({150.0, 150.0}, 1.0, 0.01, 4.0);
  s.name = "crowded";
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(30, 30), Eigen::Vector2d(36, 31), Eigen::Vector2d(33, 37)}) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = dynamics;
    sensor.initial_position = p;
    s.sensors.push_back(sensor);
  }
  return s;
}

// Three sensors on a still target's mass over 1.2 s (12 world steps), FoVs overlapping: P_d,
// control cost and separation all count.
sim::Scenario HuddleScenario() {
  sim::Scenario s = planners::testing::StillTargetScenario({100.0, 100.0}, 4.0, 0.05, 1.2);
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(94, 100), Eigen::Vector2d(103, 104), Eigen::Vector2d(101, 95)}) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = sim::VehicleDynamics::DoubleIntegrator(4.0, 0.5);
    sensor.initial_position = p;
    s.sensors.push_back(sensor);
  }
  return s;
}

std::vector<Eigen::VectorXd> InitialStates(const sim::Scenario& s) {
  std::vector<Eigen::VectorXd> starts;
  for (const sim::SensorSpec& sensor : s.sensors) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(sensor.dynamics.StateDim());
    x.head<2>() = *sensor.initial_position;
    starts.push_back(x);
  }
  return starts;
}

// Calls f(m, i, l, gap) for every separation time m and pair i < l of `fine`, with
// gap = Required + margin - distance (> 0: within the margin of touching).
template <typename F>
void ForEveryPairTime(const planners::ControlProblem& problem, const sim::NetworkPositions& fine,
                      double margin, F&& f) {
  for (std::size_t m = 0; m < fine.size(); ++m) {
    for (int i = 0; i < problem.NumVehicles(); ++i) {
      for (int l = i + 1; l < problem.NumVehicles(); ++l) {
        const int row = static_cast<int>(m);
        f(row, i, l, problem.Required(row, i, l) + margin - (fine[m][i] - fine[m][l]).norm());
      }
    }
  }
}

}  // namespace

TEST_CASE("the costate gradient matches finite differences with separation inside intervals",
          "[control]") {
  for (const sim::VehicleDynamics& dynamics : {sim::VehicleDynamics::SingleIntegrator(4.0),
                                               sim::VehicleDynamics::DoubleIntegrator(3.0, 0.5)}) {
    for (const int coarsening : {1, 2}) {
      const sim::Scenario scenario = CrowdedScenario(dynamics);
      const planners::PlanningContext context(scenario);
      // 4 world steps per control, separation checked at each; coarsened, 8 per control.
      const planners::ControlProblem fine(context, scenario, InitialStates(scenario), 10, 0, 10,
                                          0.05, 4);
      const planners::ControlProblem problem = coarsening > 1 ? fine.Coarsened(coarsening) : fine;
      const int steps = problem.NumSteps();
      std::mt19937_64 rng(7);
      std::uniform_real_distribution<double> uniform(-0.8, 0.8);
      planners::ControlPlan u(steps, std::vector<Eigen::Vector2d>(3));
      for (auto& row : u) {
        for (Eigen::Vector2d& v : row) v = {uniform(rng), uniform(rng)};
      }
      planners::SeparationMultipliers multipliers;
      multipliers.rho = 0.3;
      multipliers.margin = 0.2;
      problem.UpdateMultipliers(u, multipliers);  // some pairs carry a gamma, others only rho
      REQUIRE_FALSE(multipliers.gamma.empty());
      planners::ControlPlan grad;
      const planners::ProblemValue value = problem.Evaluate(u, multipliers, &grad);
      REQUIRE(value.coverage == 0.0);
      REQUIRE(value.penalty > 0.0);
      const double h = 1e-6;
      for (int k = 0; k < steps; ++k) {
        for (int i = 0; i < 3; ++i) {
          for (int c = 0; c < 2; ++c) {
            planners::ControlPlan plus = u, minus = u;
            plus[k][i][c] += h;
            minus[k][i][c] -= h;
            const double numeric = (problem.Evaluate(plus, multipliers).merit -
                                    problem.Evaluate(minus, multipliers).merit) /
                                   (2 * h);
            INFO("k " << k << " i " << i << " c " << c << " nx " << dynamics.StateDim()
                      << " coarsening " << coarsening);
            CHECK(grad[k][i][c] == Approx(numeric).margin(1e-8).epsilon(1e-5));
          }
        }
      }
    }
  }
}

TEST_CASE("a coarsened problem is the fine one with each control held", "[control]") {
  const sim::Scenario scenario = HuddleScenario();
  const planners::PlanningContext context(scenario);
  const int factor = 3;
  const planners::ControlProblem fine(context, scenario, InitialStates(scenario), 12, 0, 12, 0.05,
                                      1);
  CHECK_THROWS_AS(fine.Coarsened(5), std::invalid_argument);  // 5 does not divide 12
  CHECK_THROWS_AS(fine.Coarsened(1), std::invalid_argument);
  const planners::ControlProblem coarse = fine.Coarsened(factor);
  REQUIRE(coarse.NumSteps() == 4);
  REQUIRE(coarse.SeparationSubsteps() == factor);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  planners::ControlPlan coarse_plan(4, std::vector<Eigen::Vector2d>(3));
  for (auto& row : coarse_plan) {
    for (Eigen::Vector2d& v : row) v = {uniform(rng), uniform(rng)};
  }
  planners::ControlPlan held;
  for (int k = 0; k < 12; ++k) held.push_back(coarse_plan[k / factor]);
  // The same trajectory at the same separation times.
  const sim::NetworkPositions coarse_rows = coarse.FineRollout(coarse_plan);
  const sim::NetworkPositions fine_rows = fine.FineRollout(held);
  REQUIRE(coarse_rows.size() == fine_rows.size());
  for (std::size_t m = 0; m < fine_rows.size(); ++m) {
    for (int i = 0; i < 3; ++i) CHECK((coarse_rows[m][i] - fine_rows[m][i]).norm() < 1e-9);
  }
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 0.1;
  multipliers.margin = 0.5;
  fine.UpdateMultipliers(held, multipliers);
  REQUIRE_FALSE(multipliers.gamma.empty());
  const planners::ProblemValue c = coarse.Evaluate(coarse_plan, multipliers);
  const planners::ProblemValue f = fine.Evaluate(held, multipliers);
  REQUIRE(f.max_violation > 0.0);
  // Control cost, separation term and violation are the fine problem's ...
  CHECK(c.control_cost == Approx(f.control_cost).epsilon(1e-12));
  CHECK(c.penalty == Approx(f.penalty).epsilon(1e-9));
  CHECK(c.max_violation == Approx(f.max_violation).epsilon(1e-9));
  // ... and P_d is the fine problem's at every factor-th time, the coarse interval ends.
  double coverage = 0.0;
  for (int k = factor - 1; k < 12; k += factor) {
    for (int i = 0; i < 3; ++i) coverage += fine.Pd(k, i, fine_rows[k][i]);
  }
  coverage /= 4;
  REQUIRE(coverage > 0.1);
  CHECK(c.coverage == Approx(coverage).epsilon(1e-9));
}

TEST_CASE("separation counts the times inside a control interval", "[control]") {
  // Two sensors 12 m apart crossing paths head-on within one control interval: at its ends they
  // are apart, in the middle they meet.
  sim::Scenario scenario = CrowdedScenario(sim::VehicleDynamics::SingleIntegrator(12.0));
  scenario.sensors.resize(2);
  scenario.sensors[0].initial_position = Eigen::Vector2d(30, 30);
  scenario.sensors[1].initial_position = Eigen::Vector2d(42, 30);
  const planners::PlanningContext context(scenario);
  const int steps = 4;  // 1 s per control
  planners::ControlPlan u(steps, std::vector<Eigen::Vector2d>(2, Eigen::Vector2d::Zero()));
  u[0][0] = {1.0, 0.0};  // 12 m right
  u[0][1] = {-1.0, 0.0};
  const auto violation = [&](int substeps) {
    const planners::ControlProblem problem(context, scenario, InitialStates(scenario), steps, 0,
                                           steps, 0.0, substeps);
    return problem.MaxViolation(u);
  };
  CHECK(violation(1) == 0.0);                         // the ends: 12 m apart
  CHECK(violation(2) == Approx(100.0).margin(1e-9));  // the midpoint: both at x = 36
}

TEST_CASE("the pair search finds every pair a brute-force search finds", "[control]") {
  // 60 sensors of three radii packed around the origin (negative cells too), random controls:
  // the largest violation over every separation time equals an all-pairs search's.
  sim::Scenario scenario = CrowdedScenario(sim::VehicleDynamics::SingleIntegrator(6.0));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> place(-25.0, 25.0);
  std::uniform_real_distribution<double> control(-1.0, 1.0);
  const sim::SensorSpec prototype = scenario.sensors.front();
  scenario.sensors.clear();
  for (int i = 0; i < 60; ++i) {
    sim::SensorSpec sensor = prototype;
    sensor.fov_radius = std::array{3.0, 5.0, 8.0}[i % 3];
    sensor.initial_position = Eigen::Vector2d(place(rng), place(rng));
    scenario.sensors.push_back(sensor);
  }
  const planners::PlanningContext context(scenario);
  const int steps = 8;
  const planners::ControlProblem problem(context, scenario, InitialStates(scenario), steps, 0,
                                         steps, 0.0, 5);
  planners::ControlPlan u(steps, std::vector<Eigen::Vector2d>(scenario.sensors.size()));
  for (auto& row : u) {
    for (Eigen::Vector2d& v : row) v = {control(rng), control(rng)};
  }
  const sim::NetworkPositions fine = problem.FineRollout(u);
  double brute = 0.0;
  int overlapping = 0;
  for (std::size_t m = 0; m < fine.size(); ++m) {
    for (int i = 0; i < problem.NumVehicles(); ++i) {
      for (int l = i + 1; l < problem.NumVehicles(); ++l) {
        const double required = problem.Required(static_cast<int>(m), i, l);
        const double c = required * required - (fine[m][i] - fine[m][l]).squaredNorm();
        if (c > 0.0) ++overlapping;
        brute = std::max(brute, c);
      }
    }
  }
  REQUIRE(overlapping > 1000);  // a dense case: many pairs in many cells
  CHECK(problem.MaxViolation(u) == brute);
  // The penalty sees the same pairs: at rho > 0 with no multipliers, Phi falls by exactly the
  // brute-force sum of the quadratic terms of the pairs within the margin.
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 0.5;
  multipliers.margin = 0.1;
  double expected = 0.0;
  ForEveryPairTime(problem, fine, multipliers.margin, [&](int, int, int, double gap) {
    if (gap > 0.0) expected += multipliers.rho * gap * gap / 2.0;
  });
  expected /= 5.0 * steps;  // per separation time of an interval, per interval
  CHECK(problem.Evaluate(u, multipliers).penalty == Approx(expected).epsilon(1e-12));

  // With multipliers, every carried pair counts once with its gamma and every other pair within
  // the margin once with none: psi = (max(0, gamma + rho gap)^2 - gamma^2) / (2 rho). A plan
  // moved from the one the multipliers came from, so some carried pairs have parted.
  problem.UpdateMultipliers(u, multipliers);
  for (auto& row : u) {
    for (Eigen::Vector2d& v : row) v = (v + Eigen::Vector2d(control(rng), control(rng))) / 2;
  }
  const sim::NetworkPositions moved = problem.FineRollout(u);
  std::map<std::uint64_t, double> gamma(multipliers.gamma.begin(), multipliers.gamma.end());
  REQUIRE(gamma.size() > 1000);
  int carried_apart = 0, joining = 0;
  double augmented = 0.0;
  ForEveryPairTime(problem, moved, multipliers.margin, [&](int m, int i, int l, double gap) {
    const auto it = gamma.find(planners::ControlProblem::Key(m, i, l));
    const double g = it == gamma.end() ? 0.0 : it->second;
    if (it == gamma.end() && gap <= 0.0) return;
    carried_apart += it != gamma.end() && gap <= 0.0 ? 1 : 0;
    joining += it == gamma.end() ? 1 : 0;
    const double active = std::max(0.0, g + multipliers.rho * gap);
    augmented += (active * active - g * g) / (2.0 * multipliers.rho);
  });
  REQUIRE(carried_apart > 0);
  REQUIRE(joining > 0);
  augmented /= 5.0 * steps;
  CHECK(problem.Evaluate(u, multipliers).penalty == Approx(augmented).epsilon(1e-12));
}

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
  // on the mean first and need the restart (VimSettings::restart_loss). With two threads the
  // restart runs from the outset, and is stopped in the first case.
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
