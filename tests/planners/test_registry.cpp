#include <algorithm>
#include <catch2/catch.hpp>

#include "support/scripted_planner.hpp"
#include "trackcover/planners/preflight.hpp"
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

TEST_CASE("planner parameters: an exclusive bound says > and refuses the bound itself",
          "[registry]") {
  const std::vector<planners::ParamDecl> decls = {
      {"weight", planners::ParamType::kDouble, "0.5", planners::Exclusive(0.0), 1.0, {}, "w"},
      {"tiny", planners::ParamType::kDouble, "1", 1e-9, std::nullopt, {}, "t"}};
  auto message = [&](const std::string& key, const std::string& value) {
    try {
      planners::ValidateParams("p", decls, {LocatedParam(key, value)});
    } catch (const sim::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("weight", "0"), Catch::Contains("> 0,") && Catch::Contains("got 0"));
  CHECK(message("weight", "1e-300") == "no error");
  CHECK(message("weight", "1") == "no error");
  // Bounds are shown as written, never rounded to "0.000000" by std::to_string.
  CHECK_THAT(message("tiny", "0"), Catch::Contains(">= 1e-09"));
}

TEST_CASE("planner parameters: the builtin weights and tolerances that must be positive say so",
          "[registry]") {
  // control_weight = 0 was refused as "expected ... >= 0.000000 ..., got 0": its rule is > 0.
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const std::vector<std::pair<std::string, std::string>> positive = {
      {"grid", "control_weight"}, {"random", "control_weight"}, {"greedy", "control_weight"},
      {"vim", "feedback_weight"}, {"vim", "initial_rho"},       {"direct", "feedback_weight"},
      {"direct", "tolerance"}};
  for (const auto& [planner, param] : positive) {
    INFO(planner << "." << param);
    const planners::PlannerEntry* entry = registry.Find(planner);
    REQUIRE(entry != nullptr);
    try {
      planners::ValidateParams(planner, entry->params, {LocatedParam(param, "0")});
      FAIL("0 was accepted");
    } catch (const sim::ScenarioError& e) {
      CHECK_THAT(e.message(), Catch::Contains(param + " (number, > 0,"));
    }
    CHECK_NOTHROW(planners::ValidateParams(planner, entry->params, {LocatedParam(param, "1e-6")}));
  }
  // No declared bound is shown as a rounded number.
  for (const planners::PlannerEntry& entry : registry.Entries()) {
    for (const planners::ParamDecl& decl : entry.params) {
      if (decl.type != planners::ParamType::kDouble || !decl.min) continue;
      try {
        planners::ValidateParams(entry.name, entry.params, {LocatedParam(decl.name, "-1e300")});
        FAIL(entry.name + "." + decl.name + " accepted -1e300");
      } catch (const sim::ScenarioError& e) {
        CHECK_THAT(e.message(), !Catch::Contains(".000000"));
      }
    }
  }
}

TEST_CASE("preflight: whatever building a planner refuses, the up-front check refuses first",
          "[registry]") {
  // validate calls CheckBeforeWork and nothing else: a refusal only `make` gave (vim's steps
  // that do not divide K) made validate say ok to what run refused.
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  sim::Scenario base = testing::SmallScenario(2);  // K = 100
  std::vector<sim::Scenario> cases;
  for (const std::string& name : registry.Names()) {
    const planners::PlannerEntry* entry = registry.Find(name);
    const bool has_steps =
        std::any_of(entry->params.begin(), entry->params.end(),
                    [](const planners::ParamDecl& d) { return d.name == "steps"; });
    for (const char* steps : {"0", "7", "50"}) {
      sim::Scenario s = base;
      s.planner.name = name;
      s.planner.where = {"s.yaml", 30, 3};
      if (has_steps) s.planner.params.push_back(LocatedParam("steps", steps));
      cases.push_back(s);
      if (!has_steps) break;
    }
  }
  for (const sim::Scenario& s : cases) {
    INFO(s.planner.name << (s.planner.params.empty() ? "" : " steps=" + s.planner.params[0].value));
    std::string up_front;
    try {
      planners::CheckBeforeWork(registry, s);
    } catch (const sim::ScenarioError& e) {
      up_front = e.what();
    }
    std::string building;
    try {
      const planners::PlanningContext context(s);
      registry.Create(context);
    } catch (const sim::ScenarioError& e) {
      building = e.what();
    }
    if (!building.empty()) CHECK(up_front == building);
  }
  sim::Scenario vim = base;
  vim.planner.name = "vim";
  vim.planner.params = {LocatedParam("steps", "7")};
  CHECK_THROWS_WITH(planners::CheckBeforeWork(registry, vim),
                    Catch::StartsWith("s.yaml:12:7: planner.params.steps: steps = 7 must divide"));
}
