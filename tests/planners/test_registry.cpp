#include <algorithm>
#include <catch2/catch.hpp>

#include "support/scripted_planner.hpp"
#include "trackcover/planners/registry.hpp"

using namespace trackcover;

namespace {
sim::PlannerParam LocatedParam(std::string key, std::string value) {
  return {std::move(key), std::move(value), sim::SourceLocation{"s.yaml", 12, 7}};
}
}  // namespace

TEST_CASE("the builtin registry holds grid and random", "[registry]") {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const auto names = registry.Names();
  CHECK(std::find(names.begin(), names.end(), "grid") != names.end());
  CHECK(std::find(names.begin(), names.end(), "random") != names.end());
  for (const planners::PlannerEntry& entry : registry.Entries()) {
    CHECK(!entry.summary.empty());
    for (const planners::ParamDecl& decl : entry.params) CHECK(!decl.doc.empty());
  }
}

TEST_CASE("an unknown planner names the known ones and the location", "[registry]") {
  sim::Scenario scenario = testing::SmallScenario(2);
  scenario.planner.name = "vim2";
  scenario.planner.where = {"s.yaml", 30, 3};
  try {
    planners::BuiltinPlanners().Create(planners::PlanningContext(scenario));
    FAIL("expected an error");
  } catch (const sim::ScenarioError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("s.yaml:30:3"));
    CHECK_THAT(what, Catch::Contains("planner.name"));
    CHECK_THAT(what, Catch::Contains("grid"));
  }
}

TEST_CASE("planner parameters are typed and range-checked", "[registry]") {
  const std::vector<planners::ParamDecl> decls = {
      {"gain", planners::ParamType::kDouble, "1.5", 0.0, 10.0, {}, "a gain"},
      {"iterations", planners::ParamType::kInt, "20", 1.0, std::nullopt, {}, "a count"},
      {"warm", planners::ParamType::kBool, "false", std::nullopt, std::nullopt, {}, "a flag"},
      {"init",
       planners::ParamType::kChoice,
       "grid",
       std::nullopt,
       std::nullopt,
       {"grid", "greedy"},
       "a choice"}};
  const planners::ParamValues defaults = planners::ValidateParams("p", decls, {});
  CHECK(defaults.Double("gain") == 1.5);
  CHECK(defaults.Int("iterations") == 20);
  CHECK(defaults.Bool("warm") == false);
  CHECK(defaults.Choice("init") == "grid");

  const planners::ParamValues set = planners::ValidateParams(
      "p", decls,
      {LocatedParam("gain", "2.5"), LocatedParam("warm", "true"), LocatedParam("init", "greedy")});
  CHECK(set.Double("gain") == 2.5);
  CHECK(set.Bool("warm"));
  CHECK(set.Choice("init") == "greedy");

  auto message = [&](std::vector<sim::PlannerParam> given) {
    try {
      planners::ValidateParams("p", decls, given);
    } catch (const sim::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message({LocatedParam("gian", "1")}), Catch::Contains("s.yaml:12:7") &&
                                                       Catch::Contains("no parameter 'gian'") &&
                                                       Catch::Contains("gain (number"));
  CHECK_THAT(message({LocatedParam("gain", "fast")}), Catch::Contains("expected a number"));
  CHECK_THAT(message({LocatedParam("gain", "11")}), Catch::Contains("<= 10"));
  CHECK_THAT(message({LocatedParam("iterations", "2.5")}), Catch::Contains("expected an integer"));
  CHECK_THAT(message({LocatedParam("iterations", "0")}), Catch::Contains(">= 1"));
  CHECK_THAT(message({LocatedParam("warm", "yes")}), Catch::Contains("true or false"));
  CHECK_THAT(message({LocatedParam("init", "vim")}), Catch::Contains("one of grid greedy"));
}
