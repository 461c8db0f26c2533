// Issue 19 item 3: `converged` means the first-order test of the bounded, separated problem
// (first_order_optimality.hpp), for every optimal-control method.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "planner_test_support.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;
using planners::testing::FlyPlanner;
using planners::testing::Param;
using planners::testing::StaticTargetScenario;

TEST_CASE("first-order test: vim converges at a static target's optimum, not after one step",
          "[vim][optimality]") {
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}});
  // (hamiltonian's line search stalls at stationarity ~1 there: not converged, and says so.)
  const std::string method = "adjoint_lbfgs";
  // The merit-change and step tests off (tolerance 1e-12), so only the first-order test or the
  // cap can end the run: it must end on the test, well before the cap.
  const planners::FlownPlan vim = FlyPlanner(
      scenario, "vim",
      {Param("init", "zero"), Param("second_start", "none"), Param("steps", "50"),
       Param("method", method), Param("tolerance", "1e-12"), Param("max_iterations", "3000")});
  REQUIRE(vim.report.optimality.has_value());
  const sim::OptimalityReport& o = *vim.report.optimality;
  INFO(method << ": stationarity " << o.stationarity << " (tolerance " << o.stationarity_tolerance
              << "), violation " << o.separation_violation_m2 << " m^2, iterations "
              << vim.report.iterations);
  CHECK(vim.report.fallback.empty());
  CHECK(o.stationarity <= o.stationarity_tolerance);
  CHECK(o.separation_violation_m2 <= o.separation_tolerance_m2);
  CHECK(vim.report.converged);
  CHECK(vim.report.iterations < 3000);

  // Capped at one iteration from u = 0: far from the optimum, so the test fails.
  const planners::FlownPlan capped =
      FlyPlanner(scenario, "vim",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", "50"),
                  Param("method", method), Param("max_iterations", "1"),
                  Param("round_iterations", "1"), Param("max_rounds", "1")});
  REQUIRE(capped.report.optimality.has_value());
  INFO("capped: stationarity " << capped.report.optimality->stationarity);
  CHECK(capped.report.optimality->stationarity > capped.report.optimality->stationarity_tolerance);
  CHECK_FALSE(capped.report.converged);
}

TEST_CASE("first-order test: a stalled method is not converged", "[vim][optimality]") {
  // The Hamiltonian step's Armijo search finds no ascent long before the optimum (its u* is
  // bang-bang at alpha 1e-4): its own stop fires, the first-order test does not.
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}});
  const planners::FlownPlan vim =
      FlyPlanner(scenario, "vim",
                 {Param("init", "zero"), Param("second_start", "none"), Param("steps", "50"),
                  Param("method", "hamiltonian")});
  REQUIRE(vim.report.optimality.has_value());
  INFO("stationarity " << vim.report.optimality->stationarity);
  CHECK(vim.report.optimality->stationarity > vim.report.optimality->stationarity_tolerance);
  CHECK_FALSE(vim.report.converged);
}

TEST_CASE("first-order test: direct, with the separation active", "[direct][optimality]") {
  // Both sensors want the mean, so they end held apart at r_i + r_l: the test needs the
  // multipliers fitted to the plan (EstimateSeparationMultipliers; Phi's own projected gradient
  // is ~0.7 there). SLSQP at its default tolerance stops on Phi's relative change
  // (FTOL_REACHED) short of a stationary point, and the test says it is not converged; run to
  // a tight tolerance it ends on one (a local optimum: J 0.873 against Ipopt's 0.897, which
  // meets the test too, at 2e-6, but takes 1.5 s).
  const sim::Scenario scenario = StaticTargetScenario({{88.0, 100.0}, {100.0, 111.0}});
  const auto fly = [&](const std::string& tolerance) {
    return FlyPlanner(
        scenario, "direct",
        {Param("init", "zero"), Param("second_start", "none"), Param("steps", "10"),
         Param("solver", "slsqp"), Param("tolerance", tolerance), Param("max_iterations", "5000")});
  };
  const planners::FlownPlan tight = fly("1e-14");
  REQUIRE(tight.report.optimality.has_value());
  const sim::OptimalityReport& o = *tight.report.optimality;
  INFO("tight: stationarity " << o.stationarity << ", violation " << o.separation_violation_m2
                              << " m^2, status " << tight.report.solver_status);
  CHECK(o.separation_violation_m2 <= o.separation_tolerance_m2);
  CHECK(o.stationarity <= o.stationarity_tolerance);
  CHECK(tight.report.converged);

  const planners::FlownPlan loose = fly("1e-6");
  REQUIRE(loose.report.optimality.has_value());
  INFO("default tolerance: stationarity " << loose.report.optimality->stationarity << ", J "
                                          << loose.objective << " against " << tight.objective);
  CHECK(loose.report.optimality->stationarity > loose.report.optimality->stationarity_tolerance);
  CHECK_FALSE(loose.report.converged);
}
