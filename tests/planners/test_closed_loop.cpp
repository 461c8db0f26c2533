#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "planner_test_support.hpp"
#include "support/scripted_planner.hpp"
#include "trackcover/planners/evaluation.hpp"

using namespace trackcover;
using planners::testing::Param;

namespace {

// FNV-1a over the bytes of every flown position and control: a golden fingerprint of a plan.
std::uint64_t Fingerprint(const planners::FlownPlan& flown) {
  std::uint64_t hash = 1469598103934665603ULL;
  auto mix = [&](double value) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &value, sizeof value);
    for (unsigned char b : bytes) hash = (hash ^ b) * 1099511628211ULL;
  };
  for (const auto& row : flown.positions) {
    for (const auto& p : row) mix(p.x()), mix(p.y());
  }
  for (const auto& row : flown.controls) {
    for (const auto& u : row) mix(u.x()), mix(u.y());
  }
  return hash;
}

}  // namespace

// loop = open (the default) flies exactly what it flew before the closed loop existed: the
// golden values were recorded on the commit before it (dc00ef9).
TEST_CASE("open-loop planners fly the plans they flew before the closed loop", "[closed_loop]") {
  sim::Scenario scenario = testing::SmallScenario(4);
  scenario.seed = 3;
  const planners::PlanningContext context(scenario);
  struct Case {
    std::string planner;
    std::vector<sim::PlannerParam> params;
    std::uint64_t golden;
  };
  const std::vector<Case> cases = {
      {"vim", {}, 12903260656668641501ULL},
      {"vim", {Param("replan_period", "2")}, 18357825641311690605ULL},
      {"greedy", {}, 4104477997955200099ULL},
      {"potential", {}, 1368556801185064937ULL},
  };
  for (const Case& c : cases) {
    auto planner = planners::testing::MakePlanner(context, c.planner, c.params);
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, scenario);
    const std::uint64_t print = Fingerprint(flown);
    INFO(c.planner << " with " << c.params.size() << " parameters: " << print);
    CHECK(print == c.golden);
  }
}
