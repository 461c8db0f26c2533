// White-box tests of the ControlProblem (the optimal-control core's discretised problem): the
// costate gradient (with separation times inside the control intervals) against finite
// differences, coarsening, and the separation pairs against brute force. The solvers that run
// on it (box quasi-Newton, RunVim) are tested in test_vim_optimizer.cpp.
#include <array>
#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "control_problem_support.hpp"
#include "optimal_control/control_problem.hpp"
#include "planner_test_support.hpp"
#include "trackcover/planners/context.hpp"

using namespace trackcover;
using planners::testing::HuddleScenario;
using planners::testing::InitialStates;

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
      const planners::ControlPlan u = planners::testing::RandomPlan(steps, 3, 0.8, rng);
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
  const planners::ControlPlan coarse_plan = planners::testing::RandomPlan(4, 3, 1.0, rng);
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
  planners::ControlProblem problem(context, scenario, InitialStates(scenario), steps, 0, steps, 0.0,
                                   5);
  // The x sweep (below ControlProblem::kCellSearchSensors), then the cells.
  const bool cells = GENERATE(false, true);
  if (cells) problem.SetCellSearchSensors(1);
  INFO((cells ? "cells" : "x sweep"));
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

TEST_CASE("an evaluation split over threads gives the same bits as one thread", "[control]") {
  // Twelve sensors around a still target's mass, crowded enough that many pairs touch (each
  // sensor in several), with multipliers carried by some: every sum that rounding could order
  // differently is in play, and the split must add them in the one-thread order.
  sim::Scenario scenario = planners::testing::StillTargetScenario({100.0, 100.0}, 9.0, 0.5, 2.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> around(85.0, 115.0);
  for (int i = 0; i < 12; ++i) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 4.0 + (i % 3);
    sensor.dynamics = i % 2 == 0 ? sim::VehicleDynamics::SingleIntegrator(5.0)
                                 : sim::VehicleDynamics::DoubleIntegrator(4.0, 0.5);
    sensor.initial_position = Eigen::Vector2d(around(rng), around(rng));
    scenario.sensors.push_back(sensor);
  }
  const planners::PlanningContext context(scenario);
  const int steps = scenario.NumSteps() / 4;
  const planners::ControlProblem one(context, scenario, InitialStates(scenario), steps, 0, steps,
                                     1e-3, 4);
  const planners::ControlPlan u = planners::testing::RandomPlan(steps, 12, 1.0, rng);
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 0.3;
  multipliers.margin = 0.2;
  one.UpdateMultipliers(u, multipliers);
  REQUIRE(multipliers.gamma.size() > 50);
  planners::ControlPlan grad_one, costate_one;
  const planners::ProblemValue value_one = one.Evaluate(u, multipliers, &grad_one, &costate_one);
  REQUIRE(value_one.coverage > 0.0);
  REQUIRE(value_one.penalty > 0.0);
  for (const int parts : {2, 3}) {
    planners::ControlProblem split = one;
    split.SplitEvaluations(std::make_shared<planners::WorkSplit>(parts));
    planners::ControlPlan grad, costate;
    const planners::ProblemValue value = split.Evaluate(u, multipliers, &grad, &costate);
    INFO(parts << " parts");
    CHECK(value.merit == value_one.merit);
    CHECK(value.coverage == value_one.coverage);
    CHECK(value.penalty == value_one.penalty);
    CHECK(value.max_violation == value_one.max_violation);
    CHECK(grad == grad_one);
    CHECK(costate == costate_one);
    // Without a gradient too (a line search's trial points).
    CHECK(split.Evaluate(u, multipliers).merit == one.Evaluate(u, multipliers).merit);
  }
}

TEST_CASE("sensors that start too close in a cluster part at a shared rate", "[control]") {
  // A chain of three sensors 4 m apart (FoVs of 5 m) and, far from it, a lone pair 4 m apart.
  // The pair parts at half the rate its vehicles surely reach, each chain pair at half that
  // again (1 / (3 - 1)): the middle sensor cannot flee both neighbours at once.
  sim::Scenario scenario = planners::testing::StillTargetScenario({100.0, 100.0}, 1.0, 0.01, 2.0);
  planners::testing::AddSensors(
      scenario,
      {Eigen::Vector2d(20, 20), Eigen::Vector2d(24, 20), Eigen::Vector2d(28, 20),
       Eigen::Vector2d(150, 150), Eigen::Vector2d(154, 150)},
      5.0, 4.0);
  const planners::PlanningContext context(scenario);
  const int steps = scenario.NumSteps();
  const planners::ControlProblem problem(context, scenario, InitialStates(scenario), steps, 0,
                                         steps, 1e-3, 1);
  // Single integrator at 4 m/s: a vehicle surely covers 4 t; the pair must be 4 + 4 t apart.
  // Row 15 (t = 1.6 s): the lone pair's ramp has ended, the chain's have not.
  for (const int m : {0, 3, 6, 15}) {
    const double t = (m + 1) * scenario.time_step;
    INFO("row " << m);
    CHECK(problem.Required(m, 3, 4) == Approx(std::min(10.0, 4.0 + 4.0 * t)));
    CHECK(problem.Required(m, 0, 1) == Approx(std::min(10.0, 4.0 + 2.0 * t)));
    CHECK(problem.Required(m, 1, 2) == Approx(std::min(10.0, 4.0 + 2.0 * t)));
    CHECK(problem.Required(m, 0, 2) == Approx(std::min(10.0, 8.0 + 2.0 * t)));
  }
  // Far pairs, and every pair once its ramp has reached r_i + r_l, keep r_i + r_l.
  CHECK(problem.Required(0, 0, 3) == 10.0);
  CHECK(problem.Required(steps - 1, 3, 4) == 10.0);
}
