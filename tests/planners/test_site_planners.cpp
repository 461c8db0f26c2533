#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>
#include <sstream>

#include "sites/assignment.hpp"
#include "sites/grid_planner.hpp"
#include "sites/random_planner.hpp"
#include "sites/separation_keeper.hpp"
#include "sites/site_planner.hpp"
#include "support/fingerprint.hpp"
#include "support/paper_fig5.hpp"
#include "support/scripted_planner.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;

TEST_CASE("minimum-cost assignment equals brute force over all permutations", "[assignment]") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + trial % 7;
    Eigen::MatrixXd cost(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) cost(i, j) = std::floor(10.0 * sim::UniformOpen01(rng));
    }
    const std::vector<int> assignment = planners::MinCostAssignment(cost);
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += cost(i, assignment[i]);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double c = 0.0;
      for (int i = 0; i < n; ++i) c += cost(i, perm[i]);
      best = std::min(best, c);
    } while (std::next_permutation(perm.begin(), perm.end()));
    CHECK(total == best);
    std::vector<int> sorted = assignment;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  }
}

TEST_CASE("grid sites are n distinct cell centres inside the region", "[grid]") {
  const sim::Region region{0.0, 600.0, -150.0, 300.0};
  for (int n : {1, 9, 20, 37}) {
    const auto sites = planners::GridSites(region, n);
    REQUIRE(static_cast<int>(sites.size()) == n);
    for (const auto& s : sites) CHECK(region.Contains(s));
    for (std::size_t a = 0; a < sites.size(); ++a) {
      for (std::size_t b = a + 1; b < sites.size(); ++b) CHECK((sites[a] - sites[b]).norm() > 1.0);
    }
  }
  // n = 20 on 600 x 450 m: 6 columns x 4 rows of 100 x 112.5 m cells, the last row holding 2.
  const auto sites = planners::GridSites(region, 20);
  CHECK(sites[0].x() == Approx(50.0));
  CHECK(sites[0].y() == Approx(-150.0 + 56.25));
  CHECK(sites[19].y() == Approx(-150.0 + 3.5 * 112.5));
  CHECK(sites[18].x() + sites[19].x() == Approx(600.0));  // the partial row is centred
}

TEST_CASE("random sites are seeded, inside the region and FoV-separated", "[random]") {
  const sim::Region region{0.0, 600.0, -150.0, 300.0};
  const auto a = planners::RandomSites(region, 20, 1, 10.0);
  CHECK(a == planners::RandomSites(region, 20, 1, 10.0));
  CHECK(a != planners::RandomSites(region, 20, 2, 10.0));
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(region.Contains(a[i]));
    for (std::size_t j = i + 1; j < a.size(); ++j) CHECK((a[i] - a[j]).norm() >= 10.0);
  }
}

namespace {
// Runs a site planner in the world and returns the final distance of each vehicle to its site.
std::vector<double> FinalSiteErrors(const sim::Scenario& scenario, planners::SitePlanner& planner,
                                    double* max_control) {
  const sim::MissionRecord record = sim::RunMission(scenario, planner, scenario.seed);
  std::vector<double> errors;
  for (int i = 0; i < scenario.NumSensors(); ++i) {
    errors.push_back(
        (record.vehicle_states.back()[i].head<2>() - planner.AssignedSites()[i]).norm());
  }
  *max_control = 0.0;
  for (const auto& step : record.controls) {
    for (const auto& u : step) *max_control = std::max(*max_control, u.cwiseAbs().maxCoeff());
  }
  return errors;
}
}  // namespace

TEST_CASE("site planners drive every vehicle onto its site within the bounds", "[grid]") {
  sim::Scenario scenario = testing::SmallScenario(6);
  scenario.seed = 3;
  SECTION("single integrator") {
    planners::SitePlanner planner(
        "grid",
        [](const sim::Scenario& s, const auto&) { return planners::GridSites(s.region, 6); }, 1e-3);
    double max_control = 0.0;
    for (double e : FinalSiteErrors(scenario, planner, &max_control)) CHECK(e < 1e-6);
    CHECK(max_control <= 1.0);
  }
  SECTION("double integrator") {
    for (auto& sensor : scenario.sensors) {
      sensor.dynamics = sim::VehicleDynamics::DoubleIntegrator(5.0, 0.2);
    }
    scenario.tf = 30.0;
    scenario.targets[0].model.intervals.back().end = 30.0;
    planners::SitePlanner planner(
        "grid",
        [](const sim::Scenario& s, const auto&) { return planners::GridSites(s.region, 6); }, 1e-3);
    double max_control = 0.0;
    for (double e : FinalSiteErrors(scenario, planner, &max_control)) CHECK(e < 0.05);
    CHECK(max_control <= 1.0);
  }
}

TEST_CASE("site planners assign sites by minimum total travel", "[grid]") {
  sim::Scenario scenario = testing::SmallScenario(2);
  scenario.sensors[0].initial_position = Eigen::Vector2d(90.0, 25.0);
  scenario.sensors[1].initial_position = Eigen::Vector2d(10.0, 25.0);
  planners::SitePlanner planner(
      "grid", [](const sim::Scenario& s, const auto&) { return planners::GridSites(s.region, 2); },
      1e-3);
  const auto starts = sim::InitialPositions(scenario, 1);
  std::vector<Eigen::VectorXd> states;
  for (const auto& p : starts) states.push_back(p);
  planner.Setup(scenario, states);
  CHECK(planner.AssignedSites()[0].x() == Approx(75.0));  // the right-hand site
  CHECK(planner.AssignedSites()[1].x() == Approx(25.0));
}

TEST_CASE("a seeded paper_fig5 mission is reproducible to a golden fingerprint", "[determinism]") {
  sim::Scenario scenario = testing::PaperFig5Scenario();
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  for (const char* name : {"grid", "random"}) {
    scenario.planner.name = name;
    scenario.planner.params.clear();
    const planners::PlanningContext context(scenario);
    auto first = registry.Create(context);
    auto second = registry.Create(context);
    sim::MissionOptions options;
    options.num_targets = 4;
    const auto a = sim::RunMission(scenario, *first, 1234, options);
    const auto b = sim::RunMission(scenario, *second, 1234, options);
    CHECK(testing::MissionFingerprint(a) == testing::MissionFingerprint(b));
    const auto c = sim::RunMission(scenario, *second, 1235, options);
    CHECK(testing::MissionFingerprint(a) != testing::MissionFingerprint(c));
    UNSCOPED_INFO(name << " fingerprint " << testing::MissionFingerprint(a));
    // Golden value recorded from this build; a change means the mission is no longer the same.
    if (std::string(name) == "grid")
      CHECK(testing::MissionFingerprint(a) == 10004999335562316522ULL);
  }
}

TEST_CASE("the separation keeper parts crossing drives and never closes a pair in", "[sites]") {
  // Six single integrators swap ends of a line (0 <-> 5, 1 <-> 4, 2 <-> 3), straight through one
  // another, and two more start 3 m apart with sites 40 m apart: kept apart, no pair that starts
  // apart ever comes within r_i + r_l, and the close pair only ever moves apart.
  const double dt = 0.1;
  const sim::DiscreteDynamics dynamics =
      sim::Discretize(sim::VehicleDynamics::SingleIntegrator(5.0), dt);
  std::vector<Eigen::Vector2d> starts, sites;
  for (int i = 0; i < 6; ++i) starts.emplace_back(15.0 * i, 0.0);
  for (int i = 0; i < 6; ++i) sites.push_back(starts[5 - i]);
  starts.emplace_back(40.0, 60.0);
  starts.emplace_back(43.0, 60.0);
  sites.emplace_back(20.0, 60.0);
  sites.emplace_back(60.0, 60.0);
  const int n = static_cast<int>(starts.size());
  const std::vector<double> radii(n, 5.0);
  std::vector<planners::SiteTracker> trackers;
  for (const Eigen::Vector2d& site : sites) {
    trackers.emplace_back(dynamics, 1e-3);
    trackers.back().SetSite(site);
  }
  std::vector<int> priority(n);
  std::iota(priority.begin(), priority.end(), 0);
  const planners::SeparationKeeper keeper(std::vector<sim::DiscreteDynamics>(n, dynamics), radii,
                                          priority);
  const auto fly = [&](bool kept) {
    std::vector<Eigen::VectorXd> states;
    for (const Eigen::Vector2d& p : starts) states.emplace_back(p);
    std::vector<std::vector<Eigen::Vector2d>> positions(1, starts);
    std::vector<Eigen::Vector2d> controls(n);
    for (int k = 0; k < 400; ++k) {
      for (int i = 0; i < n; ++i) controls[i] = trackers[i].Control(states[i]);
      if (kept) keeper.Filter(states, controls);
      for (int i = 0; i < n; ++i) {
        CHECK(controls[i].cwiseAbs().maxCoeff() <= 1.0);
        states[i] = dynamics.ad * states[i] + dynamics.bd * controls[i];
      }
      positions.emplace_back();
      for (const Eigen::VectorXd& s : states) positions.back().push_back(s.head<2>());
    }
    return positions;
  };
  const auto straight = fly(false);
  const auto kept = fly(true);
  CHECK(planners::SeparationViolationOnceApart(straight, radii).violation > 50.0);
  const planners::SeparationOnceApart apart = planners::SeparationViolationOnceApart(kept, radii);
  CHECK(apart.violation == 0.0);
  CHECK(apart.pairs_never_apart == 0);
  for (std::size_t k = 1; k < kept.size(); ++k) {
    CHECK((kept[k][6] - kept[k][7]).norm() >= (kept[k - 1][6] - kept[k - 1][7]).norm());
  }
}

TEST_CASE("separation once apart counts a pair from the step it first parts", "[sites]") {
  // FoVs of 5 m, all three overlapping at the start. Pair (0, 1) starts 4 m apart, parts at
  // step 2 (10 m) and closes to 8 m at step 3: that counts. Pair (0, 2) starts 7.2 m apart and
  // parts at step 1; pair (1, 2) stays 6 m apart and never parts.
  const std::vector<double> radii(3, 5.0);
  const std::vector<std::vector<Eigen::Vector2d>> positions = {
      {{0, 0}, {4, 0}, {4, 6}},
      {{-5, 0}, {4, 0}, {4, 6}},
      {{-6, 0}, {4, 0}, {4, 6}},
      {{-4, 0}, {4, 0}, {4, 6}},
  };
  const planners::SeparationOnceApart apart =
      planners::SeparationViolationOnceApart(positions, radii);
  CHECK(apart.violation == Approx(36.0));  // (0, 1) at step 3: 100 - 8^2
  CHECK(apart.pairs_never_apart == 1);     // (1, 2)
  // The plain maximum counts the start's overlaps as well: (0, 1) at the start, 100 - 16.
  CHECK(planners::MaxSeparationViolation(positions[0], radii) == Approx(84.0));
}
