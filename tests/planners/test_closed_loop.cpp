#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "closed_loop/predictive.hpp"
#include "closed_loop/replan_schedule.hpp"
#include "optimal_control/belief_replan.hpp"
#include "optimal_control/optimal_control_planner.hpp"
#include "optimal_control/search_start.hpp"
#include "optimal_control/vim_planner.hpp"
#include "planner_test_support.hpp"
#include "support/fingerprint.hpp"
#include "support/scripted_planner.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/coverage_field.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_belief.hpp"

using namespace trackcover;
using planners::testing::Param;

namespace {

// Every flown position and control: a golden fingerprint of a plan.
std::uint64_t Fingerprint(const planners::FlownPlan& flown) {
  testing::Fingerprinter hash;
  for (const auto& row : flown.positions) {
    for (const auto& p : row) hash.Mix(p.x()), hash.Mix(p.y());
  }
  for (const auto& row : flown.controls) {
    for (const auto& u : row) hash.Mix(u.x()), hash.Mix(u.y());
  }
  return hash.Value();
}

}  // namespace

// loop = open (the default) flies exactly what it flew before the closed loop existed: the
// golden values were recorded on the commit before it (dc00ef9). Four sensors are below
// kKeepApartSensors, so issue 21's rules leave them alone too: greedy's default transit is
// its direct one there.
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
      {"greedy", {Param("transit", "direct")}, 4104477997955200099ULL},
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

TEST_CASE("re-plans come every period since the last, and at a new detection after spacing",
          "[closed_loop]") {
  // Period 10 steps, spacing 4, on a grid of 2 steps; detection reports at steps 3-6 (one
  // target held in view: one new detection), then at 9 and at 21.
  planners::ReplanSchedule schedule(10, 4, 2, true);
  const std::vector<int> reported = {3, 4, 5, 6, 9, 21};
  std::vector<int> replans;
  for (int k = 0; k < 40; ++k) {
    sim::Observation observation;
    observation.step = k;
    observation.new_detection = std::find(reported.begin(), reported.end(), k) != reported.end();
    if (schedule.Due(observation)) replans.push_back(k);
  }
  // 3 is new: served at 4 on the grid (at once: Setup's plan is no re-plan); 4-6 hold the
  // target in view, nothing new; 9 is new, 5 steps after 4, served at 10 on the grid (before
  // the clock's 14); the clock then runs from 10: 20; 21 is new but within 4 steps of 20, so
  // it waits until 24; the clock runs from 24: 34.
  CHECK(replans == std::vector<int>{4, 10, 20, 24, 34});
  // Without detections it is the open loop's clock: every 10 steps from Setup.
  planners::ReplanSchedule clock(10, 4, 2, false);
  std::vector<int> ticks;
  for (int k = 0; k < 40; ++k) {
    sim::Observation observation;
    observation.step = k;
    observation.new_detection = k == 3;
    if (clock.Due(observation)) ticks.push_back(k);
  }
  CHECK(ticks == std::vector<int>{10, 20, 30});
}

TEST_CASE("closed-loop parameters are refused with their location and what is expected",
          "[closed_loop]") {
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const auto refusal = [&](const std::string& planner, std::vector<sim::PlannerParam> params) {
    sim::Scenario scenario = testing::SmallScenario(2);
    scenario.planner.name = planner;
    scenario.planner.params = std::move(params);
    try {
      registry.Validate(scenario);
    } catch (const sim::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const sim::SourceLocation line{"s.yaml", 12, 7};
  for (const std::string planner : {"vim", "greedy", "potential", "direct"}) {
    INFO(planner);
    // Below the world's 0.1 s step: refused at the key's line.
    const std::string below =
        refusal(planner, {{"loop", "closed", line}, {"replan_period", "0.05", line}});
    const std::string open_below = refusal(planner, {{"replan_period", "0.05", line}});
    for (const std::string& what :
         planner == "direct" ? std::vector{open_below} : std::vector{below, open_below}) {
      CHECK_THAT(what, Catch::Contains("s.yaml:12:7"));
      CHECK_THAT(what, Catch::Contains("planner.params.replan_period"));
      CHECK_THAT(what, Catch::Contains("below the world's time step 0.1 s"));
    }
    if (planner == "direct") continue;
    CHECK(refusal(planner, {{"loop", "closed", line}, {"replan_period", "0.1", line}}).empty());
    CHECK(refusal(planner, {{"loop", "closed", line}, {"replan_spacing", "0", line}}).empty());
    CHECK_THAT(refusal(planner, {{"loop", "closed", line}, {"replan_spacing", "0.01", line}}),
               Catch::Contains("planner.params.replan_spacing"));
    // Set for an open loop that would never read it.
    CHECK_THAT(refusal(planner, {{"replan_spacing", "3", line}}),
               Catch::Contains("applies to loop=closed only"));
  }
  // vim's open loop re-plans from the prior; greedy's and potential's never do.
  CHECK(refusal("vim", {{"replan_period", "2", line}}).empty());
  // vim's re-plans on the belief: their settings mean nothing in open loop. At their defaults
  // (however written) they pass.
  for (const auto& [name, value, same] :
       {std::tuple{"predictive_cell", "1", "0"}, std::tuple{"replan_hold", "2", "1"},
        std::tuple{"replan_horizon", "20", "15.0"}, std::tuple{"replan_iterations", "20", "10"},
        std::tuple{"search_start", "none", "greedy"}, std::tuple{"first_look", "false", "true"}}) {
    INFO(name);
    const std::string open = refusal("vim", {{name, value, line}});
    CHECK_THAT(open, Catch::Contains("applies to loop=closed only"));
    CHECK_THAT(open, Catch::Contains("s.yaml:12:7"));
    CHECK(refusal("vim", {{"loop", "closed", line}, {name, value, line}}).empty());
    CHECK(refusal("vim", {{name, same, line}}).empty());
  }
  CHECK_THAT(refusal("greedy", {{"replan_period", "2", line}}),
             Catch::Contains("applies to loop=closed only"));
  CHECK_THAT(refusal("potential", {{"loop", "shut", line}}), Catch::Contains("open closed"));
}

namespace {

// One sensor 15 m below a still target, x1 ~ N((100, 100), 25 I), over 6 s.
sim::Scenario EmptiedRegionScenario() {
  sim::Scenario s = planners::testing::StillTargetScenario({100.0, 100.0}, 25.0, 0.05, 6.0);
  s.seed = 3;
  sim::SensorSpec sensor;
  sensor.fov_radius = 5.0;
  sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(5.0);
  sensor.initial_position = Eigen::Vector2d(100.0, 85.0);
  s.sensors = {sensor};
  return s;
}

// The prior's belief at t, emptied by pd = 1 looks that saw nothing over x <= 100 (disks on a
// 4 m lattice with 5 m radii cover that half plane's mass).
std::vector<sim::TargetBelief> LeftHalfEmptied(const sim::Scenario& s, double t) {
  std::vector<sim::TargetBelief> beliefs = {
      sim::TargetBelief(s.targets[0].model, {}, sim::MakeStream(s.seed, sim::kStreamBelief))};
  beliefs.front().PredictTo(t);
  std::vector<sim::Look> looks;
  for (double x = 76.0; x <= 100.0; x += 4.0) {
    for (double y = 72.0; y <= 128.0; y += 4.0) {
      sim::Look look;
      look.position = {std::min(x, 95.0), y};  // disks end at x = 100
      look.radius = 5.0;
      looks.push_back(look);
    }
  }
  sim::UpdateBeliefs(beliefs, looks);
  return beliefs;
}

}  // namespace

TEST_CASE("a closed-loop planner steers away from where the looks saw nothing", "[closed_loop]") {
  const sim::Scenario scenario = EmptiedRegionScenario();
  const planners::PlanningContext context(scenario);
  const int step = 10;  // the first re-plan on the clock, at 1 s
  const std::vector<sim::TargetBelief> emptied = LeftHalfEmptied(scenario, scenario.TimeAt(step));
  REQUIRE(emptied.front().ProbabilityInDisk({97.0, 100.0}, 3.0) == 0.0);
  REQUIRE(emptied.front().MeanPosition().x() > 103.0);  // the mass left is to the right
  for (const std::string name : {"vim", "greedy", "potential"}) {
    // Each loop flown from the same start: the open loop heads for the prior's peak; the
    // closed loop re-plans every second from the emptied belief (no look after it).
    double x[2];
    for (const bool closed : {false, true}) {
      auto planner = planners::testing::MakePlanner(
          context, name,
          closed ? std::vector{Param("loop", "closed"), Param("replan_period", "1")}
                 : std::vector<sim::PlannerParam>{});
      CHECK(planner->UsesBelief() == closed);
      std::vector<Eigen::VectorXd> states = {Eigen::Vector2d(100.0, 85.0)};
      planner->Setup(scenario, states);
      const sim::DiscreteDynamics d =
          sim::Discretize(scenario.sensors[0].dynamics, scenario.time_step);
      std::vector<sim::TargetBelief> beliefs = emptied;
      std::vector<Eigen::Vector2d> u(1);
      for (int k = 0; k < scenario.NumSteps(); ++k) {
        sim::Observation observation;
        observation.step = k;
        observation.time = scenario.TimeAt(k);
        observation.vehicle_states = states;
        if (closed && k >= step) {
          beliefs.front().PredictTo(observation.time);
          observation.beliefs = beliefs;
        }
        planner->Act(observation, u);
        states[0] = d.ad * states[0] + d.bd * u[0].cwiseMax(-1.0).cwiseMin(1.0);
      }
      x[closed] = states[0].x();
    }
    INFO(name << ": the open loop ends at x = " << x[0] << ", the closed loop at x = " << x[1]);
    CHECK(std::abs(x[0] - 100.0) < 1.0);
    CHECK(x[1] > x[0] + 2.0);
  }
}

namespace {

// One sensor on the middle of a fan of tracks over 6 s: the target leaves (20, 50) at 4-6 m/s,
// its heading within 0.6 rad of +x.
sim::Scenario FanScenario() {
  sim::Scenario s = testing::SmallScenario(1);
  s.region = {0.0, 100.0, 0.0, 100.0};
  s.tf = 6.0;
  s.seed = 5;
  s.targets[0].model.initial_mean = {20.0, 50.0};
  s.targets[0].model.initial_covariance = 9.0 * Eigen::Matrix2d::Identity();  // 1 m belief cells
  s.targets[0].model.intervals.front().end = 6.0;
  s.targets[0].model.intervals.front().heading = sim::ScalarDistribution::Uniform(-0.6, 0.6);
  s.sensors[0].initial_position = Eigen::Vector2d(30.0, 50.0);
  return s;
}

}  // namespace

TEST_CASE("after a detection the re-planned vim keeps a sensor on the belief's mean",
          "[closed_loop]") {
  // At 2 s a look at the upper edge of the fan reports the target: the belief is then the
  // particles that went that way. Open-loop vim keeps flying its plan for the prior's middle;
  // closed-loop vim re-plans at once (the detection) and follows the belief.
  const sim::Scenario scenario = FanScenario();
  const planners::PlanningContext context(scenario);
  const int detection_step = 20;
  std::vector<sim::TargetBelief> beliefs = {sim::TargetBelief(
      scenario.targets[0].model, {}, sim::MakeStream(scenario.seed, sim::kStreamBelief))};
  beliefs.front().PredictTo(scenario.TimeAt(detection_step));
  sim::Look look;
  look.position = {20.0 + 10.0 * std::cos(0.5), 50.0 + 10.0 * std::sin(0.5)};
  look.radius = 5.0;
  look.detected = true;
  sim::UpdateBeliefs(beliefs, std::vector<sim::Look>{look});
  // The belief's mean from the detection to Tf (no look after it).
  std::vector<Eigen::Vector2d> mean(scenario.NumSteps() + 1);
  {
    sim::TargetBelief ahead = beliefs.front();
    for (int k = detection_step; k <= scenario.NumSteps(); ++k) {
      ahead.PredictTo(scenario.TimeAt(k));
      mean[k] = ahead.MeanPosition();
    }
  }
  int within[2] = {0, 0};
  for (const bool closed : {false, true}) {
    auto planner = planners::testing::MakePlanner(
        context, "vim",
        closed ? std::vector{Param("init", "zero"), Param("second_start", "none"),
                             Param("loop", "closed"), Param("replan_period", "100")}
               : std::vector{Param("init", "zero"), Param("second_start", "none")});
    std::vector<Eigen::VectorXd> states;
    for (const sim::SensorSpec& sensor : scenario.sensors)
      states.push_back(*sensor.initial_position);
    planner->Setup(scenario, states);
    std::vector<sim::DiscreteDynamics> d;
    for (const sim::SensorSpec& sensor : scenario.sensors) {
      d.push_back(sim::Discretize(sensor.dynamics, scenario.time_step));
    }
    std::vector<sim::TargetBelief> flown = beliefs;
    std::vector<Eigen::Vector2d> u(1);
    for (int k = 0; k < scenario.NumSteps(); ++k) {
      sim::Observation observation;
      observation.step = k;
      observation.time = scenario.TimeAt(k);
      observation.vehicle_states = states;
      if (k >= detection_step) {
        flown.front().PredictTo(observation.time);
        observation.beliefs = flown;
        observation.new_detection = k == detection_step;
      }
      planner->Act(observation, u);
      states[0] = d[0].ad * states[0] + d[0].bd * u[0].cwiseMax(-1.0).cwiseMin(1.0);
      if (k + 1 > detection_step && (states[0].head<2>() - mean[k + 1]).norm() <= 5.0) {
        ++within[closed];
      }
    }
  }
  const int after = scenario.NumSteps() - detection_step;
  INFO("steps with a sensor within r of the belief's mean, of "
       << after << ": open loop " << within[0] << ", closed loop " << within[1]);
  CHECK(within[1] >= within[0] + after / 4);
}

TEST_CASE("closed-loop missions are the same whatever the thread count",
          "[closed_loop][determinism]") {
  sim::Scenario scenario = FanScenario();
  scenario.tf = 4.0;
  scenario.targets[0].model.intervals.front().end = 4.0;
  const std::vector<std::uint64_t> seeds = {11, 12};
  for (const std::string name : {"vim", "greedy", "potential"}) {
    INFO(name);
    const std::vector<sim::PlannerParam> params = {Param("loop", "closed"),
                                                   Param("replan_period", "1")};
    const auto fly = [&](const planners::PlanningContext& context, std::uint64_t seed) {
      auto planner = planners::testing::MakePlanner(context, name, params);
      return testing::MissionFingerprint(sim::RunMission(scenario, *planner, seed));
    };
    // One thread, each mission after the other.
    const planners::PlanningContext one(scenario, 1);
    std::vector<std::uint64_t> sequential;
    for (const std::uint64_t seed : seeds) sequential.push_back(fly(one, seed));
    // The missions at once on two threads sharing a context that precomputes on two.
    const planners::PlanningContext two(scenario, 2);
    std::vector<std::uint64_t> parallel(seeds.size());
    {
      std::vector<std::jthread> workers;
      for (std::size_t m = 0; m < seeds.size(); ++m) {
        workers.emplace_back([&, m] { parallel[m] = fly(two, seeds[m]); });
      }
    }
    CHECK(parallel == sequential);
    // Two different flights (the seed draws the track and the belief's particles), so the
    // comparison is not of one flight with itself.
    CHECK(sequential[0] != sequential[1]);
  }
}

namespace {

// A re-plan's inputs at world step `step`: the vehicles at their initial positions and the
// prior's belief predicted to then, on the default predictive grid. The observation points into
// the members, so the struct is neither copied nor moved.
struct ReplanInputs {
  ReplanInputs(const sim::Scenario& scenario, const planners::PlanningContext& context, int step)
      : grid(planners::PredictiveGrid(scenario, context.Coverage().Grid(), 0.0)) {
    for (const sim::SensorSpec& sensor : scenario.sensors)
      states.push_back(*sensor.initial_position);
    beliefs.emplace_back(scenario.targets[0].model, sim::BeliefSettings{},
                         sim::MakeStream(scenario.seed, sim::kStreamBelief));
    observation.step = step;
    observation.time = scenario.TimeAt(step);
    if (step > 0) beliefs.front().PredictTo(observation.time);
    observation.vehicle_states = states;
    observation.beliefs = beliefs;
  }
  ReplanInputs(const ReplanInputs&) = delete;
  ReplanInputs& operator=(const ReplanInputs&) = delete;

  std::vector<Eigen::VectorXd> states;
  std::vector<sim::TargetBelief> beliefs;
  sim::GridGeometry grid;
  sim::Observation observation;
};

}  // namespace

TEST_CASE("a re-plan with a horizon re-plans that far ahead and keeps the plan after it",
          "[closed_loop]") {
  const sim::Scenario scenario = FanScenario();
  const planners::PlanningContext context(scenario);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::ParamValues values =
      planners::ValidateParams("vim", registry.Find("vim")->params, {Param("loop", "closed")});
  const int plan_steps = planners::OptimalControlPlanner::PlanSteps(scenario, values);
  const double plan_dt = (scenario.tf - scenario.t0) / plan_steps;
  const int first = plan_steps / 5;
  const int remaining = plan_steps - first;
  REQUIRE(remaining >= 8);
  // A tail that no optimiser would leave as it is: the kept part is then told apart.
  planners::ControlPlan tail(remaining, std::vector<Eigen::Vector2d>(1));
  for (int k = 0; k < remaining; ++k) tail[k][0] = {0.9 * std::sin(0.7 * k), -0.4};
  ReplanInputs inputs(scenario, context, first * (scenario.NumSteps() / plan_steps));
  sim::Observation& observation = inputs.observation;
  const sim::GridGeometry& grid = inputs.grid;
  planners::BeliefReplan replan = planners::VimBeliefReplan(values);
  const auto replanned = [&](double horizon, int hold) {
    replan.horizon = horizon;
    replan.hold = hold;
    return planners::ReplanTail(scenario, observation, grid, plan_steps, first, replan,
                                values.Double("alpha"), tail);
  };
  // 3.5 intervals ahead: 4 intervals, which are 2 whole controls of 2 intervals.
  for (const int hold : {1, 2}) {
    INFO("hold " << hold);
    const planners::ReplannedTail windowed = replanned(3.5 * plan_dt, hold);
    CHECK(windowed.window == 4);
    REQUIRE(windowed.controls.size() == tail.size());
    bool moved = false;
    for (int k = 0; k < remaining; ++k) {
      if (k >= windowed.window) CHECK(windowed.controls[k][0] == tail[k][0]);
      if (k < windowed.window && windowed.controls[k][0] != tail[k][0]) moved = true;
    }
    CHECK(moved);
  }
  const planners::ReplannedTail two_controls = replanned(2.5 * plan_dt, 2);
  CHECK(two_controls.window == 4);  // 3 intervals ahead, rounded up to whole held controls
  // No horizon, or one past Tf: the re-plan covers what remains, the same to the bit.
  const planners::ReplannedTail to_tf = replanned(0.0, 1);
  const planners::ReplannedTail past_tf = replanned(2.0 * scenario.tf, 1);
  CHECK(to_tf.window == remaining);
  CHECK(past_tf.window == remaining);
  CHECK(to_tf.controls == past_tf.controls);
  CHECK(to_tf.controls != tail);
  // The windowed problem is the remaining one cut short.
  CHECK(planners::PredictiveProblem(scenario, observation, grid, plan_steps, first, 1,
                                    values.Double("alpha"), 4)
            .NumSteps() == 4);
}

TEST_CASE("before any report a re-plan starts from greedy's sites where the plan sees nothing",
          "[closed_loop]") {
  // The sensor waits far from the fan: no disk it can reach from its plan (u = 0) holds any of
  // the belief, so the objective's gradient is zero there and the optimiser leaves it idle.
  sim::Scenario scenario = FanScenario();
  scenario.sensors[0].initial_position = Eigen::Vector2d(65.0, 80.0);
  const planners::PlanningContext context(scenario);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::ParamValues values =
      planners::ValidateParams("vim", registry.Find("vim")->params, {Param("loop", "closed")});
  const int plan_steps = planners::OptimalControlPlanner::PlanSteps(scenario, values);
  const int first = plan_steps / 5;
  const planners::ControlPlan tail(plan_steps - first,
                                   std::vector<Eigen::Vector2d>(1, Eigen::Vector2d::Zero()));
  ReplanInputs inputs(scenario, context, first * (scenario.NumSteps() / plan_steps));
  sim::Observation& observation = inputs.observation;
  const sim::GridGeometry& grid = inputs.grid;
  planners::BeliefReplan replan = planners::VimBeliefReplan(values);
  const auto replanned = [&] {
    return planners::ReplanTail(scenario, observation, grid, plan_steps, first, replan,
                                values.Double("alpha"), tail);
  };

  const planners::ReplannedTail idle = replanned();
  CHECK(idle.coverage < 1e-9);
  CHECK(idle.controls == tail);
  CHECK_FALSE(idle.from_search_start);

  replan.search_start = planners::GreedySearchStart(context);
  const planners::ReplannedTail searched = replanned();
  INFO("idle J " << idle.coverage << ", from greedy's sites " << searched.start_coverage << " -> "
                 << searched.coverage);
  CHECK(searched.from_search_start);
  CHECK(searched.coverage > 0.05);
  CHECK(searched.coverage >= searched.start_coverage);
  CHECK(searched.max_violation == 0.0);

  // Once a sensor has reported (a false alarm as much as a detection), the tail alone: the same
  // re-plan to the bit as without a search start.
  const std::vector<sim::DetectionEvent> reports = {
      {1, scenario.TimeAt(1), 0, sim::DetectionEvent::kFalseAlarm, {65.0, 80.0}}};
  observation.detections_so_far = reports;
  const planners::ReplannedTail reported = replanned();
  CHECK_FALSE(reported.from_search_start);
  CHECK(reported.controls == idle.controls);
  CHECK(reported.coverage == idle.coverage);
}

TEST_CASE("before any report a re-plan is rated by what its looks see first", "[closed_loop]") {
  // A still target, x1 ~ N((100, 100), 100 I), and four 5 m sensors 12 m from its mean.
  sim::Scenario scenario = planners::testing::StillTargetScenario({100.0, 100.0}, 100.0, 0.05, 6.0);
  scenario.seed = 2;
  scenario.sensors.clear();
  for (int i = 0; i < 4; ++i) {
    sim::SensorSpec sensor;
    sensor.fov_radius = 5.0;
    sensor.dynamics = sim::VehicleDynamics::SingleIntegrator(5.0);
    sensor.initial_position =
        Eigen::Vector2d(100.0 + 12.0 * std::cos(1.7 * i), 100.0 + 12.0 * std::sin(1.7 * i));
    scenario.sensors.push_back(sensor);
  }
  const int n = scenario.NumSensors();
  const planners::PlanningContext context(scenario);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  const planners::ParamValues values =
      planners::ValidateParams("vim", registry.Find("vim")->params, {Param("loop", "closed")});
  const int plan_steps = planners::OptimalControlPlanner::PlanSteps(scenario, values);
  REQUIRE(plan_steps == scenario.NumSteps());  // a planner interval is a world step here
  const planners::ControlPlan tail(plan_steps,
                                   std::vector<Eigen::Vector2d>(n, Eigen::Vector2d::Zero()));
  ReplanInputs inputs(scenario, context, 0);
  sim::Observation& observation = inputs.observation;
  const sim::GridGeometry& grid = inputs.grid;
  const std::vector<Eigen::VectorXd>& states = inputs.states;
  planners::BeliefReplan replan = planners::VimBeliefReplan(values);
  REQUIRE(replan.first_look);  // the default
  const auto replanned = [&] {
    return planners::ReplanTail(scenario, observation, grid, plan_steps, 0, replan,
                                values.Double("alpha"), tail);
  };
  // The rating assembled here from its definition: (1/K) sum_k sum_i P_d of sensor i at t_k on
  // the predictive less what the plan's looks at t_1 .. t_{k-1} see, the plan flown from the
  // starts.
  const auto seen_first = [&](const planners::ControlPlan& controls) {
    const sim::DiscreteDynamics d =
        sim::Discretize(scenario.sensors[0].dynamics, (scenario.tf - scenario.t0) / plan_steps);
    std::vector<Eigen::VectorXd> s = states;
    std::vector<std::vector<Eigen::Vector2d>> positions;
    std::vector<std::vector<sim::Look>> looks;
    for (const auto& u : controls) {
      positions.emplace_back();
      looks.emplace_back();
      for (int i = 0; i < n; ++i) {
        s[i] = d.ad * s[i] + d.bd * u[i];
        positions.back().push_back(s[i].head<2>());
        sim::Look look;
        look.position = s[i].head<2>();
        look.radius = 5.0;
        looks.back().push_back(look);
      }
    }
    const sim::CoverageField field(
        planners::ObservedPredictive(observation, grid,
                                     planners::StepTimes(scenario, 0, 1, plan_steps), scenario.seed,
                                     looks),
        5.0);
    double j = 0.0;
    for (int k = 0; k < plan_steps; ++k) {
      for (int i = 0; i < n; ++i) j += field.Pd(k, positions[k][i]);
    }
    return j / plan_steps;
  };

  const planners::ReplannedTail rated = replanned();
  replan.first_look = false;
  const planners::ReplannedTail detections = replanned();
  INFO("seen first (J): the expected detections' plan " << rated.seen_first_start << ", flown "
                                                        << rated.seen_first);
  CHECK_FALSE(detections.from_first_look);
  CHECK(detections.seen_first == 0.0);  // not rated
  // Rated as defined: the expected detections' plan (the plan without the rating) and what is
  // flown, which is that plan unless the other rates higher.
  CHECK(rated.seen_first_start == Approx(seen_first(detections.controls)).epsilon(1e-9));
  CHECK(rated.seen_first == Approx(seen_first(rated.controls)).epsilon(1e-9));
  // Here the second plan's looks see more first (not so from every start: one step towards
  // the first-look optimum), so it is flown.
  CHECK(rated.from_first_look);
  CHECK(rated.seen_first > 1.1 * rated.seen_first_start);
  CHECK(rated.controls != detections.controls);
  // Less than the expected detections: every look after the first counts less what it re-sees.
  CHECK(rated.seen_first_start < 0.8 * detections.coverage);

  // Once a sensor has reported, the expected detections alone: the same re-plan to the bit.
  const std::vector<sim::DetectionEvent> reports = {
      {1, scenario.TimeAt(1), 0, sim::DetectionEvent::kFalseAlarm, {100.0, 100.0}}};
  observation.detections_so_far = reports;
  replan.first_look = true;
  const planners::ReplannedTail reported = replanned();
  CHECK_FALSE(reported.from_first_look);
  CHECK(reported.seen_first == 0.0);
  CHECK(reported.controls == detections.controls);
}
