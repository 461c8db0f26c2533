// The closed-loop evaluation (--loop closed): each (condition, track) is its own mission. A
// planner that does not react must give exactly the open loop's figures, track for track; a
// planner that reacts must be flown with its track in the world, and the copies of one set-up
// planner must fly as freshly set-up planners would.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "montecarlo_test_support.hpp"
#include "support/scripted_planner.hpp"
#include "trackcover/eval/closed_loop.hpp"
#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/mission.hpp"

using namespace trackcover;

namespace {

// Stays put until a sensor reports the target, then drives every vehicle at full speed along
// the target's first heading (Table I: -pi/3 .. -pi/6): it reacts, so its motion depends on the
// track.
class Pursue : public sim::Planner {
 public:
  explicit Pursue(bool copyable) : copyable_(copyable) {}
  std::string Name() const override { return "pursue"; }
  void Setup(const sim::Scenario&, std::span<const Eigen::VectorXd>) override {}
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    if (observation.detections_so_far.empty()) return;
    for (Eigen::Vector2d& u : controls) u = Eigen::Vector2d(std::cos(-0.8), std::sin(-0.8));
  }
  std::unique_ptr<sim::Planner> Clone() const override {
    return copyable_ ? std::make_unique<Pursue>(*this) : nullptr;
  }

 private:
  bool copyable_;
};

planners::PlannerEntry PursueEntry(bool copyable, int* made) {
  planners::PlannerEntry entry;
  entry.name = "pursue";
  entry.make = [copyable, made](const planners::PlanningContext&, const planners::ParamValues&) {
    ++*made;
    return std::make_unique<Pursue>(copyable);
  };
  return entry;
}

// Four sensors around where the target is expected after one step (heading about -pi/4 at
// about 14.5 m/s), so that most tracks are inside a FoV at once.
void PlaceSensorsOnThePath(sim::Scenario& scenario) {
  const Eigen::Vector2d expected =
      scenario.targets[0].model.initial_mean + 0.5 * 14.5 * Eigen::Vector2d(1.0, -1.0).normalized();
  for (int i = 0; i < 4; ++i) {
    scenario.sensors[i].initial_position =
        expected + 3.0 * Eigen::Vector2d(i % 2 ? 1 : -1, i / 2 ? 1 : -1);
  }
}

// Everything but the timings.
std::string Reproducible(eval::PlannerOutcome outcome) {
  eval::ConditionOutcome condition;
  outcome.plan_seconds = outcome.fly_seconds = outcome.metric_seconds = 0.0;
  condition.planners.push_back(std::move(outcome));
  return eval::EncodeCondition(condition);
}

}  // namespace

TEST_CASE("a planner that does not react gives the open loop's figures in the closed loop",
          "[montecarlo][closed-loop]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  eval::MonteCarloSpec spec;
  spec.planners = eval::LoopLabels({"grid", "random"}, eval::LoopMode::kBoth);
  REQUIRE(spec.planners ==
          std::vector<std::string>{"grid", "grid:closed", "random", "random:closed"});
  spec.num_conditions = 1;
  spec.num_targets = 16;
  spec.base_seed = 21;
  const eval::ConditionOutcome outcome = eval::EvaluateCondition(context, registry, spec, 0);
  for (std::size_t p = 0; p < spec.planners.size(); p += 2) {
    const eval::PlannerOutcome& open = outcome.planners[p];
    const eval::PlannerOutcome& closed = outcome.planners[p + 1];
    INFO(closed.planner);
    CHECK(closed.planner == open.planner + ":closed");
    CHECK(closed.counts.inside == open.counts.inside);
    CHECK(closed.counts.detected == open.counts.detected);
    CHECK(closed.counts.excess == open.counts.excess);
    // Track for track: the same first report and the same steps kept after it.
    CHECK(closed.detections.first_report == open.detections.first_report);
    CHECK(closed.detections.kept_steps == open.detections.kept_steps);
    CHECK(open.detections.flights == 1);
    CHECK(closed.detections.flights == static_cast<std::uint64_t>(spec.num_targets));
    CHECK(closed.max_separation_violation == open.max_separation_violation);
    CHECK(closed.contact_events == spec.num_targets * open.contact_events);
    CHECK(closed.objective == Approx(open.objective).epsilon(1e-12));
    for (std::size_t k = 0; k < open.pd_sum.size(); ++k) {
      CHECK(closed.pd_sum[k] == Approx(open.pd_sum[k]).epsilon(1e-12).margin(1e-15));
    }
  }
  // Not vacuous: some tracks were detected, some kept, and the two planners differ.
  std::uint64_t reported = 0, kept = 0;
  for (std::size_t m = 0; m < outcome.planners[1].detections.first_report.size(); ++m) {
    reported += outcome.planners[1].detections.first_report[m] > 0;
    kept += outcome.planners[1].detections.kept_steps[m];
  }
  CHECK(reported > 0);
  CHECK(kept > 0);
  CHECK(outcome.planners[1].detections.first_report != outcome.planners[3].detections.first_report);
}

TEST_CASE("a reacting planner flies each track in the world, and its copies fly as new ones",
          "[montecarlo][closed-loop]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  sim::Scenario scenario = context.scenario();
  scenario.seed = 8;
  PlaceSensorsOnThePath(scenario);
  int made = 0;
  const planners::PlannerEntry copyable = PursueEntry(true, &made);
  const planners::PlannerEntry fresh = PursueEntry(false, &made);

  // Mission 0 alone against sim::RunMission with one target (the world's own detections).
  const eval::PlannerOutcome one = eval::FlyClosedLoop(context, copyable, scenario, 1);
  Pursue planner(true);
  const sim::MissionRecord record = sim::RunMission(scenario, planner, scenario.seed);
  REQUIRE(!record.detections.empty());
  CHECK(one.detections.first_report[0] == static_cast<std::uint64_t>(record.detections[0].step));
  std::uint64_t inside_steps = 0;
  int last_step = 0;
  for (const sim::DetectionEvent& e : record.detections) {
    if (e.step != last_step) ++inside_steps;
    last_step = e.step;
  }
  CHECK(one.detections.kept_steps[0] == inside_steps - 1);

  // Six tracks: one Setup and five copies equal six planners set up one by one.
  made = 0;
  const eval::PlannerOutcome copied = eval::FlyClosedLoop(context, copyable, scenario, 6);
  CHECK(made == 1);
  made = 0;
  const eval::PlannerOutcome set_up = eval::FlyClosedLoop(context, fresh, scenario, 6);
  CHECK(made == 6);
  CHECK(Reproducible(copied) == Reproducible(set_up));
  // Before its first report it does not move in either loop, so the first reports agree; after
  // it, the closed loop reacts and the open loop (no target, no report) never does.
  Pursue open_loop(true);
  const planners::FlownPlan flown = planners::FlyPlan(context, open_loop, scenario);
  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : scenario.sensors) radii.push_back(sensor.fov_radius);
  eval::DetectionRecord open;
  eval::CountTracks(flown.positions, radii, eval::SampleTrackPositions(scenario, scenario.seed, 6),
                    &open);
  CHECK(open.first_report == copied.detections.first_report);
  CHECK(open.kept_steps != copied.detections.kept_steps);
}

TEST_CASE("with P_d < 1 and false alarms the reports are the world's draws",
          "[montecarlo][closed-loop]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  // The sensors stay where they start, four of them on the target's early path.
  planners::PlannerEntry still;
  still.name = "still";
  still.make = [](const planners::PlanningContext& c, const planners::ParamValues&) {
    return std::make_unique<testing::ConstantPlanner>(
        std::vector<Eigen::Vector2d>(c.scenario().sensors.size(), Eigen::Vector2d::Zero()));
  };
  sim::Scenario clean = context.scenario();
  clean.seed = 3;
  PlaceSensorsOnThePath(clean);
  sim::Scenario noisy = clean;
  for (sim::SensorSpec& sensor : noisy.sensors) {
    sensor.detection_probability = 0.5;
    sensor.false_alarm_rate = 0.01;
  }
  CHECK_FALSE(eval::RandomReports(clean));
  CHECK(eval::RandomReports(noisy));
  const int missions = 16;
  const eval::DetectionRecord sure =
      eval::FlyClosedLoop(context, still, clean, missions).detections;
  const eval::DetectionRecord drawn =
      eval::FlyClosedLoop(context, still, noisy, missions).detections;
  // The flights are the same: a report needs the target inside a FoV, and half the looks at it
  // miss.
  int inside = 0, reported = 0, later = 0;
  for (int m = 0; m < missions; ++m) {
    inside += sure.first_report[m] > 0;
    if (drawn.first_report[m] == 0) continue;
    ++reported;
    CHECK(sure.first_report[m] > 0);
    CHECK(drawn.first_report[m] >= sure.first_report[m]);
    later += drawn.first_report[m] > sure.first_report[m];
  }
  CHECK(inside >= missions / 2);
  CHECK(reported > 0);
  CHECK(later > 0);
  CHECK(sure.false_detections == 0);
  // Poisson(0.01) per sensor and step: 16 missions x 20 sensors x 100 steps, mean 320, SD 17.9.
  const double expected = missions * 20 * 100 * 0.01;
  CHECK(std::abs(static_cast<double>(drawn.false_detections) - expected) <
        5.0 * std::sqrt(expected));
}

namespace {

// The planner it wraps, but not copyable: FlyClosedLoop then sets one up for every mission.
class Uncopyable : public sim::Planner {
 public:
  explicit Uncopyable(std::unique_ptr<sim::Planner> planner) : planner_(std::move(planner)) {}
  std::string Name() const override { return planner_->Name(); }
  void Setup(const sim::Scenario& scenario, std::span<const Eigen::VectorXd> states) override {
    planner_->Setup(scenario, states);
  }
  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    planner_->Act(observation, controls);
  }
  bool UsesBelief() const override { return planner_->UsesBelief(); }

 private:
  std::unique_ptr<sim::Planner> planner_;
};

}  // namespace

TEST_CASE("copies of the closed-loop planners fly as planners set up for each mission",
          "[montecarlo][closed-loop]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.5);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  // potential: the cheapest closed-loop planner (vim and greedy copy the same way).
  const std::string name = "potential";
  sim::Scenario base = context.scenario();
  base.planner.name = name;  // re-planning every 10 s keeps the test cheap
  base.planner.params = {{"replan_period", "10", {"test", 0, 0}}};
  const sim::Scenario scenario = eval::LabelScenario(base, registry, name + ":closed", 5);
  const planners::PlannerEntry& entry = *registry.Find(name);
  planners::PlannerEntry uncopyable = entry;
  uncopyable.make = [&entry](const planners::PlanningContext& c,
                             const planners::ParamValues& values) {
    return std::make_unique<Uncopyable>(entry.make(c, values));
  };
  REQUIRE(scenario.planner.name == name);
  REQUIRE(scenario.planner.params.size() == 2);  // the file's, and the label's loop
  CHECK(scenario.planner.params[1].key == "loop");
  CHECK(scenario.planner.params[1].value == "closed");
  const sim::Scenario open = eval::LabelScenario(context.scenario(), registry, name, 5);
  REQUIRE(open.planner.params.size() == 1);
  CHECK(open.planner.params[0].value == "open");
  const eval::PlannerOutcome copied = eval::FlyClosedLoop(context, entry, scenario, 2);
  const eval::PlannerOutcome set_up = eval::FlyClosedLoop(context, uncopyable, scenario, 2);
  CHECK(Reproducible(copied) == Reproducible(set_up));
  // It is the closed loop: the planner reads the belief the world keeps.
  CHECK(entry.make(context, planners::ValidateParams(name, entry.params, scenario.planner.params))
            ->UsesBelief());
}
