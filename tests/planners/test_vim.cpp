#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "optimal_control/plan_ranking.hpp"
#include "planner_test_support.hpp"
#include "support/workload.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;
using planners::testing::FlyPlanner;
using planners::testing::Param;
using planners::testing::StaticTargetScenario;

namespace {

// J of the time-optimal approach to the static target from (88, 100): full speed along +x
// (12 m at 5 m/s = 2.4 s), then hold. Nothing beats it: P_d peaks at the mean.
double TimeOptimalJ(const sim::Scenario& scenario) {
  const planners::PlanningContext context(scenario);
  const sim::FastCoverage& coverage = context.WorldStepCoverage();
  sim::NetworkPositions best(scenario.NumSteps(), std::vector<Eigen::Vector2d>(1));
  for (int k = 1; k <= scenario.NumSteps(); ++k) {
    best[k - 1][0] = {std::min(100.0, 88.0 + 0.5 * k), 100.0};
  }
  return coverage.Objective(best, {5.0});
}

}  // namespace

TEST_CASE("vim reaches the known optimum of a static target", "[vim]") {
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}});
  const double j_best = TimeOptimalJ(scenario);
  // K = the world's 200 steps, so the time-optimal trajectory is representable: by default
  // solved on K = 100 first, then refined; and on one level.
  const std::string coarse_steps = GENERATE(as<std::string>{}, "100", "0");
  const planners::FlownPlan vim =
      FlyPlanner(scenario, "vim",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", "200"),
                  Param("max_iterations", "1000"), Param("coarse_steps", coarse_steps)});
  INFO("coarse_steps " << coarse_steps << ": vim J " << vim.objective << ", time-optimal J "
                       << j_best);
  CHECK(vim.objective >= 0.99 * j_best);
  CHECK(vim.objective <= j_best * (1.0 + 1e-3));  // nothing beats it
  CHECK((vim.positions.back()[0] - Eigen::Vector2d(100.0, 100.0)).norm() < 0.5);
  for (const auto& row : vim.controls) {
    for (const auto& u : row) CHECK(u.cwiseAbs().maxCoeff() <= 1.0);
  }
  // Accepted iterations never lower the merit (one sensor: no separation multipliers, so one
  // round; on two levels the history holds two problems' merits, checked round by round in
  // test_vim_optimizer).
  if (coarse_steps == "0") {
    const auto& history = vim.report.objective_history;
    REQUIRE(history.size() > 2);
    for (std::size_t i = 1; i < history.size(); ++i) CHECK(history[i] >= history[i - 1]);
  }
}

// The paper's iteration (eq. 26 on eq. 25, relaxed; paper_vim.hpp) on the same problem, as
// written (nested integrals by Euler sums) and by running sums: the same iterates.
TEST_CASE("the paper's vim reaches the known optimum of a static target", "[vim][paper]") {
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}});
  const double j_best = TimeOptimalJ(scenario);
  const auto fly = [&](const std::string& integrals, const std::string& iterations) {
    return FlyPlanner(scenario, "vim",
                      {Param("init", "zero"), Param("second_start", "none"), Param("steps", "200"),
                       Param("coarse_steps", "0"), Param("method", "paper"),
                       Param("integrals", integrals), Param("max_iterations", iterations)});
  };
  const planners::FlownPlan vim = fly("running_sums", "1000");
  INFO("paper vim J " << vim.objective << ", time-optimal J " << j_best);
  CHECK(vim.report.fallback.empty());
  CHECK(vim.objective >= 0.99 * j_best);
  CHECK(vim.objective <= j_best * (1.0 + 1e-3));
  CHECK((vim.positions.back()[0] - Eigen::Vector2d(100.0, 100.0)).norm() < 0.5);
  for (const auto& row : vim.controls) {
    for (const auto& u : row) CHECK(u.cwiseAbs().maxCoeff() <= 1.0);
  }
  // O(K^2) per iteration: a few of them.
  const planners::FlownPlan euler = fly("euler", "20");
  const planners::FlownPlan running = fly("running_sums", "20");
  CHECK(euler.controls == running.controls);
  CHECK(euler.report.objective_history == running.report.objective_history);
}

// Two independent solvers of the same problem (issue 4: within 2%); both start from u = 0.
// Under the sanitizers on a coarser grid: MUMPS's per-solve buffers, each mapped and poisoned by
// ASan, grow with K.
TEST_CASE("vim and direct agree on a small case", "[vim][direct]") {
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}, {100.0, 111.0}});
  const std::string steps = testing::FullOrSlice<std::string>("100", "25");
  const planners::FlownPlan vim =
      FlyPlanner(scenario, "vim",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", steps)});
  const planners::FlownPlan direct =
      FlyPlanner(scenario, "direct",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", steps)});
  // The paper's direct method, SQP (NLopt's SLSQP on the controls): dense, so on K = 10.
  const planners::FlownPlan sqp = FlyPlanner(scenario, "direct",
                                             {Param("init", "zero"), Param("second_start", "none"),
                                              Param("steps", "10"), Param("solver", "slsqp")});
  const planners::FlownPlan vim_10 =
      FlyPlanner(scenario, "vim",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", "10")});
  INFO("vim " << vim.objective << " direct " << direct.objective << " ("
              << direct.report.solver_status << "); K = 10: vim " << vim_10.objective << ", SLSQP "
              << sqp.objective << " (" << sqp.report.solver_status << ")");
  CHECK(vim.objective == Approx(direct.objective).epsilon(0.02));
  CHECK(sqp.objective == Approx(vim_10.objective).epsilon(0.02));
  CHECK(vim.max_separation_violation <= 1e-3);
  CHECK(direct.max_separation_violation <= 1e-3);
  CHECK(sqp.max_separation_violation <= 1e-3);
  // SLSQP stops on Phi's relative change (FTOL_REACHED), short of the first-order test that
  // `converged` means (test_first_order_optimality.cpp).
  CHECK_FALSE(sqp.report.converged);
  CHECK(direct.report.fallback.empty());
}

TEST_CASE("direct stopped by its time budget says so", "[direct]") {
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}, {100.0, 111.0}});
  const planners::FlownPlan direct =
      FlyPlanner(scenario, "direct",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", "25"),
                  Param("max_seconds", "1e-3")});
  INFO("status " << direct.report.solver_status);
  CHECK_FALSE(direct.report.converged);
  CHECK(direct.report.solver_status.find("Maximum_CpuTime_Exceeded") != std::string::npos);
}

TEST_CASE("vim keeps the FoVs apart when every sensor wants the same spot", "[vim]") {
  // Four sensors 12 m around the mean, all pulled to it: without the constraint they would
  // stack; with it they stay at least r_i + r_l = 10 m apart at every step.
  const sim::Scenario scenario =
      StaticTargetScenario({{88.0, 100.0}, {112.0, 100.0}, {100.0, 88.0}, {100.0, 112.0}});
  const planners::FlownPlan vim =
      FlyPlanner(scenario, "vim", {Param("init", "zero"), Param("second_start", "none")});
  INFO("max violation " << vim.max_separation_violation << " m^2, planner reports "
                        << vim.report.max_constraint_violation);
  CHECK(vim.max_separation_violation <= 1e-3);
  for (const auto& row : vim.controls) {
    for (const auto& u : row) CHECK(u.cwiseAbs().maxCoeff() <= 1.0);
  }
  // They did move in: the summed P_d at the end is well above what the starts give.
  CHECK(vim.pd_sum.back() > 2.0 * vim.pd_sum.front());
}

// Issue 4's claim (the paper's section V): on both paper scenarios, for every initial condition
// tried, VIM with its defaults ends above every baseline, and keeps the FoVs apart.
TEST_CASE("vim is not beaten by a baseline on the paper scenarios", "[vim][paper]") {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const std::vector<std::string> files = testing::FullOrSlice<std::vector<std::string>>(
      {"paper_fig5.yaml", "paper_fig4.yaml"}, {"paper_fig4.yaml"});
  const std::vector<std::uint64_t> seeds =
      testing::FullOrSlice<std::vector<std::uint64_t>>({11, 12}, {11});
  for (const std::string& file : files) {
    const sim::Scenario base = planners::testing::ShippedScenario(file);
    const planners::PlanningContext context(base);
    for (const std::uint64_t seed : seeds) {
      const auto fly = [&](const std::string& name) {
        const sim::Scenario condition = eval::ConditionScenario(base, name, seed);
        const planners::PlannerEntry& entry = *registry.Find(name);
        auto planner = entry.make(
            context, planners::ValidateParams(name, entry.params, condition.planner.params));
        return planners::FlyPlan(context, *planner, condition);
      };
      const planners::FlownPlan vim = fly("vim");
      INFO(file << " seed " << seed << ": vim J " << vim.objective << ", imposed violation "
                << vim.report.max_constraint_violation);
      CHECK(vim.report.max_constraint_violation <= 1e-3);
      for (const auto& row : vim.controls) {
        for (const auto& u : row) CHECK(u.cwiseAbs().maxCoeff() <= 1.0);
      }
      for (const std::string& name : registry.Names()) {
        if (name == "vim" || name == "direct") continue;
        const planners::FlownPlan baseline = fly(name);
        INFO(name << " J " << baseline.objective);
        CHECK(vim.objective > baseline.objective);
      }
    }
  }
}

TEST_CASE("vim never ends below its start, however short its run", "[vim][paper]") {
  // One iteration of one round: far from converged, and the separation weight has barely
  // started, so the optimiser's plan may well be worse than greedy's; the flown plan never is.
  sim::Scenario scenario = planners::testing::ShippedScenario();
  scenario.seed = 11;
  const planners::PlanningContext context(scenario);  // one precomputation for both
  const auto short_vim = planners::testing::MakePlanner(
      context, "vim",
      {Param("max_iterations", "1"), Param("round_iterations", "1"), Param("max_rounds", "1")});
  const planners::FlownPlan vim = planners::FlyPlan(context, *short_vim, scenario);
  const auto greedy_planner = planners::testing::MakePlanner(context, "greedy");
  const planners::FlownPlan greedy = planners::FlyPlan(context, *greedy_planner, scenario);
  INFO("vim " << vim.objective << ", greedy " << greedy.objective);
  CHECK(vim.objective >= greedy.objective);
  // One undamped step of the paper's iteration jumps to a bang-bang plan far below the start:
  // the start is flown, and the report says so, with the method's own J beside it.
  const auto jump = planners::testing::MakePlanner(
      context, "vim",
      {Param("method", "paper"), Param("relaxation", "none"), Param("max_iterations", "1"),
       Param("round_iterations", "1"), Param("max_rounds", "1")});
  const planners::FlownPlan jumped = planners::FlyPlan(context, *jump, scenario);
  INFO("paper, one undamped step: flown " << jumped.objective << ", its own "
                                          << jumped.report.optimised_objective.value_or(-1.0));
  CHECK(jumped.report.fallback == "start");
  CHECK(jumped.objective == Approx(greedy.objective).epsilon(0.01));
  REQUIRE(jumped.report.optimised_objective.has_value());
  CHECK(*jumped.report.optimised_objective < 0.5 * greedy.objective);
  CHECK(vim.report.fallback.empty() == (*vim.report.optimised_objective >= vim.objective * 0.99));
}

TEST_CASE("plans rank by separation first, then J", "[vim]") {
  using planners::PlanMerit;
  using planners::RanksAbove;
  const PlanMerit separated_low{0.0, 0.05}, separated_high{planners::kSeparatedViolation, 0.06};
  const PlanMerit overlapping_high{0.5, 0.2}, overlapping_more{2.0, 0.3};
  CHECK(RanksAbove(separated_high, separated_low));    // both apart: J decides
  CHECK(RanksAbove(separated_low, overlapping_high));  // apart beats any J bought by overlap
  CHECK_FALSE(RanksAbove(overlapping_high, separated_low));
  CHECK(RanksAbove(overlapping_high, overlapping_more));  // less overlap, whatever the J
  CHECK_FALSE(RanksAbove(separated_low, separated_low));  // strict
}

TEST_CASE("vim from a poor init flies the better of it and its second start", "[vim]") {
  // Sensors 30 m from a still target (sigma 2 m): P_d and its gradient are zero where they
  // start, so from u = 0 the optimiser cannot move; greedy's sites bring them in.
  const sim::Scenario scenario = StaticTargetScenario({{70.0, 100.0}, {130.0, 100.0}});
  const std::vector<sim::PlannerParam> quick = {Param("steps", "20")};
  const auto with = [&](std::vector<sim::PlannerParam> extra) {
    extra.insert(extra.end(), quick.begin(), quick.end());
    return FlyPlanner(scenario, "vim", extra);
  };
  const planners::FlownPlan zero_alone =
      with({Param("init", "zero"), Param("second_start", "none")});
  const planners::FlownPlan greedy_alone = with({Param("init", "greedy")});
  const planners::FlownPlan zero_then_greedy = with({Param("init", "zero")});
  INFO("J from zero " << zero_alone.objective << ", from greedy " << greedy_alone.objective
                      << ", from zero with greedy second " << zero_then_greedy.objective);
  CHECK(zero_alone.report.start == "zero");
  CHECK(greedy_alone.objective > zero_alone.objective + 0.1);
  // The same two runs, the better flown: the same trajectories, and both runs' iterations.
  CHECK(zero_then_greedy.report.start == "greedy");
  CHECK(zero_then_greedy.objective == greedy_alone.objective);
  CHECK(zero_then_greedy.report.iterations ==
        zero_alone.report.iterations + greedy_alone.report.iterations);
}
