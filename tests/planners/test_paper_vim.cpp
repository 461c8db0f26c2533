// White-box tests of the paper's VIM (paper_vim.hpp): its nested integrals by fresh Euler sums
// against the adjoint recursion's costate at the same u, and its iteration's fixed point against
// eq. 23 and the adjoint method's optimum. The static target's analytic optimum is in
// test_vim.cpp, through the planner.
#include <catch2/catch.hpp>
#include <random>

#include "control_problem_support.hpp"
#include "optimal_control/control_problem.hpp"
#include "optimal_control/paper_vim.hpp"
#include "optimal_control/vim_optimizer.hpp"
#include "planner_test_support.hpp"
#include "trackcover/planners/context.hpp"

using namespace trackcover;
using planners::testing::HuddleScenario;
using planners::testing::InitialStates;

namespace {

double MaxDifference(const planners::ControlPlan& a, const planners::ControlPlan& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      worst = std::max(worst, (a[k][i] - b[k][i]).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

// One sensor 8 m from a still target's mean over 5 s, K = 50.
struct StillTarget {
  sim::Scenario scenario;
  planners::PlanningContext context;
  planners::ControlProblem problem;
  static sim::Scenario Make() {
    sim::Scenario s = planners::testing::StillTargetScenario({100.0, 100.0}, 4.0, 0.05, 5.0);
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(5.0);
    sensor.initial_position = Eigen::Vector2d(92.0, 100.0);
    s.sensors.push_back(sensor);
    return s;
  }
  explicit StillTarget(double alpha)
      : scenario(Make()),
        context(scenario),
        problem(context, scenario, InitialStates(scenario), 50, 0, 50, alpha, 1) {}
};

}  // namespace

TEST_CASE("the paper's nested integrals by Euler sums give the adjoint recursion's costate",
          "[vim][paper]") {
  // Three sensors with FoVs overlapping, separation at four times per control interval, some
  // pairs carrying multipliers: every term of g, at the interval ends and inside them.
  const bool double_integrator = GENERATE(false, true);
  sim::Scenario scenario = HuddleScenario();
  if (!double_integrator) {
    for (sim::SensorSpec& sensor : scenario.sensors) {
      sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(4.0);
    }
  }
  const planners::PlanningContext context(scenario);
  const planners::ControlProblem problem(context, scenario, InitialStates(scenario), 3, 0, 3, 1e-4,
                                         4);
  std::mt19937_64 rng(5);
  const planners::ControlPlan u = planners::testing::RandomPlan(3, 3, 1.0, rng);
  planners::SeparationMultipliers multipliers;
  multipliers.rho = 0.3;
  multipliers.margin = 0.2;
  problem.UpdateMultipliers(u, multipliers);
  REQUIRE_FALSE(multipliers.gamma.empty());
  planners::ControlPlan costate_b;
  const planners::ProblemValue value = problem.Evaluate(u, multipliers, nullptr, &costate_b);
  REQUIRE(value.coverage > 0.0);
  REQUIRE(value.penalty > 0.0);
  const planners::ControlPlan euler =
      planners::EulerCostateProducts(problem, problem.StateGradient());
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i) {
      INFO("k " << k << " i " << i << " double integrator " << double_integrator);
      REQUIRE(costate_b[k][i].norm() > 0.0);
      CHECK(euler[k][i] == costate_b[k][i]);  // the same operations in the same order
    }
  }
}

TEST_CASE("the paper's iteration converges to eq. 23's fixed point, the adjoint method's optimum",
          "[vim][paper]") {
  // alpha = 1: the control law is smooth enough for its fixed point to be interior, and the
  // relaxed iteration reaches it; the adjoint method (projected L-BFGS) solves the same problem.
  const StillTarget still(1.0);
  const planners::ControlProblem& problem = still.problem;
  const planners::ControlPlan zero(50, std::vector<Eigen::Vector2d>(1, Eigen::Vector2d::Zero()));
  planners::PaperVimSettings settings;
  settings.tolerance = 1e-6;
  planners::ControlPlan u = zero;
  const planners::PaperRoundResult round = planners::PaperVimRound(
      problem, planners::SeparationMultipliers{}, settings, 20000, u,
      [](const planners::ProblemValue&, double) {}, [] {}, 0);
  INFO("iterations " << round.iterations << ", residual " << round.residual);
  REQUIRE(round.converged);
  // Eq. 23 at the end, by the costate of a fresh evaluation.
  planners::ControlPlan costate_b;
  problem.Evaluate(u, planners::SeparationMultipliers{}, nullptr, &costate_b);
  const planners::ControlPlan law =
      planners::Eq23Control(costate_b, problem.Alpha(), problem.NumSteps());
  CHECK(MaxDifference(law, u) <= 1e-6);
  // The sensor moves in and the bounds hold, but not everywhere: the fixed point is interior.
  CHECK(u[0][0].x() > 0.1);
  CHECK(u[0][0].x() < 1.0);
  planners::VimSettings adjoint;
  adjoint.tolerance_merit = 1e-14;
  adjoint.tolerance_control = 1e-12;
  adjoint.max_iterations = 2000;
  const planners::VimResult lbfgs = planners::RunVim(problem, zero, adjoint);
  INFO("adjoint method: iterations " << lbfgs.iterations);
  CHECK(MaxDifference(lbfgs.controls, u) < 1e-4);
  CHECK(problem.Evaluate(u, {}).merit == Approx(lbfgs.value.merit).epsilon(1e-9));
}

TEST_CASE("the paper's iteration as written does not settle, the relaxed one does",
          "[vim][paper]") {
  // With the paper's alpha the law is bang-bang: undamped, the controls flip between the bounds
  // (docs/vim.md, "The paper's VIM"). The relaxed iteration climbs to the adjoint method's J.
  const StillTarget still(1e-4);
  const planners::ControlPlan zero(50, std::vector<Eigen::Vector2d>(1, Eigen::Vector2d::Zero()));
  const auto run = [&](planners::PaperRelaxation relaxation, double* largest_change) {
    planners::PaperVimSettings settings;
    settings.relaxation = relaxation;
    planners::ControlPlan u = zero;
    *largest_change = 0.0;
    int iteration = 0;
    planners::PaperVimRound(
        still.problem, planners::SeparationMultipliers{}, settings, 1000, u,
        [&](const planners::ProblemValue&, double change) {
          if (++iteration > 900) *largest_change = std::max(*largest_change, change);
        },
        [] {}, 0);
    return still.problem.Evaluate(u, {}).coverage;
  };
  double undamped_change = 0.0;
  double relaxed_change = 0.0;
  const double undamped = run(planners::PaperRelaxation::kNone, &undamped_change);
  const double relaxed = run(planners::PaperRelaxation::kOpenLoop, &relaxed_change);
  const planners::VimResult lbfgs = planners::RunVim(still.problem, zero, planners::VimSettings{});
  INFO("J undamped " << undamped << ", relaxed " << relaxed << ", adjoint method "
                     << lbfgs.value.coverage);
  CHECK(undamped_change >= 1.0);  // still jumping from bound to bound at the end
  CHECK(relaxed_change < 0.01);
  CHECK(undamped < 0.5 * lbfgs.value.coverage);
  CHECK(relaxed >= 0.995 * lbfgs.value.coverage);
}
