// The evaluation flies each (condition, planner) once with no target and measures the flown
// positions against the M tracks. That is exact only because the planners ignore detections:
// these tests fly the same conditions in a world WITH the M targets (sim::RunMission) and
// require identical trajectories and identical detection-derived metrics.
#include <catch2/catch.hpp>
#include <set>

#include "montecarlo_test_support.hpp"
#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/mission.hpp"

using namespace trackcover;

namespace {

// Metrics 2 and 3 (and the overlap) rebuilt from the world's own detection events.
eval::TrackCounts CountsFromEvents(const sim::MissionRecord& record, int steps) {
  eval::TrackCounts counts;
  counts.inside.assign(steps, 0);
  counts.detected.assign(steps, 0);
  counts.excess.assign(steps, 0);
  std::vector<std::set<int>> targets_at(steps);
  std::vector<std::uint64_t> events_at(steps, 0);
  for (const sim::DetectionEvent& e : record.detections) {
    targets_at[e.step - 1].insert(e.target);
    ++events_at[e.step - 1];
  }
  std::set<int> ever;
  for (int k = 0; k < steps; ++k) {
    counts.inside[k] = targets_at[k].size();
    counts.excess[k] = events_at[k] - targets_at[k].size();
    ever.insert(targets_at[k].begin(), targets_at[k].end());
    counts.detected[k] = ever.size();
  }
  return counts;
}

// The encoded record with its timings zeroed: everything that must be reproducible.
std::string Reproducible(eval::ConditionOutcome outcome) {
  outcome.track_seconds = 0.0;
  for (eval::PlannerOutcome& p : outcome.planners) {
    p.plan_seconds = p.fly_seconds = p.metric_seconds = 0.0;
  }
  return eval::EncodeCondition(outcome);
}

}  // namespace

TEST_CASE("flying once without targets equals flying the world with the M targets",
          "[montecarlo][shared-motion]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.1);
  const sim::Scenario& base = context.scenario();
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  eval::MonteCarloSpec spec;
  spec.planners = {"grid", "random"};
  spec.num_conditions = 3;
  spec.num_targets = 300;
  spec.base_seed = 40;
  std::vector<double> radii;
  for (const sim::SensorSpec& s : base.sensors) radii.push_back(s.fov_radius);

  for (int c = 0; c < spec.num_conditions; ++c) {
    const eval::ConditionOutcome outcome = eval::EvaluateCondition(context, registry, spec, c);
    REQUIRE(outcome.seed == spec.base_seed + static_cast<std::uint64_t>(c));
    for (std::size_t p = 0; p < spec.planners.size(); ++p) {
      const std::string& name = spec.planners[p];
      const sim::Scenario scenario = eval::ConditionScenario(base, name, outcome.seed);
      const planners::PlannerEntry* entry = registry.Find(name);
      auto make = [&] {
        return entry->make(context,
                           planners::ValidateParams(name, entry->params, scenario.planner.params));
      };
      auto flying = make();
      const planners::FlownPlan flown = planners::FlyPlan(context, *flying, scenario);
      auto in_world = make();
      sim::MissionOptions options;
      options.num_targets = spec.num_targets;
      const sim::MissionRecord record = sim::RunMission(scenario, *in_world, outcome.seed, options);

      INFO("condition " << c << ", planner " << name);
      // Identical trajectories, bit for bit, with and without targets in the world.
      REQUIRE(record.vehicle_states.size() == flown.positions.size());
      for (std::size_t k = 0; k < flown.positions.size(); ++k) {
        for (std::size_t i = 0; i < radii.size(); ++i) {
          REQUIRE(record.vehicle_states[k][i].head<2>() == flown.positions[k][i]);
        }
      }
      // The same tracks the evaluation sampled.
      const eval::TrackPositions tracks =
          eval::SampleTrackPositions(scenario, outcome.seed, spec.num_targets);
      for (std::size_t k = 0; k < tracks.size(); ++k) {
        for (int m = 0; m < spec.num_targets; ++m) {
          REQUIRE(record.target_positions[k][m] == tracks[k][m]);
        }
      }
      // Identical detection-derived metrics, from the world's events and from the shared fly.
      const eval::TrackCounts from_events = CountsFromEvents(record, base.NumSteps());
      const eval::PlannerOutcome& measured = outcome.planners[p];
      CHECK(measured.counts.inside == from_events.inside);
      CHECK(measured.counts.detected == from_events.detected);
      CHECK(measured.counts.excess == from_events.excess);
      CHECK(measured.pd_sum == flown.pd_sum);
      CHECK(!record.detections.empty());  // the comparison is not vacuous
    }
  }
}

TEST_CASE("a condition evaluated alone equals the same condition inside a run",
          "[montecarlo][shared-motion]") {
  const planners::PlanningContext& context = testing::PaperFig5Context(0.1);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  eval::MonteCarloSpec spec;
  spec.planners = {"random", "grid"};
  spec.num_conditions = 4;
  spec.num_targets = 100;
  spec.base_seed = 7;
  std::vector<std::string> in_order;
  for (int c = 0; c < spec.num_conditions; ++c) {
    in_order.push_back(Reproducible(eval::EvaluateCondition(context, registry, spec, c)));
  }
  // Condition 3 first and alone: nothing carries over from earlier conditions.
  CHECK(Reproducible(eval::EvaluateCondition(context, registry, spec, 3)) == in_order[3]);
  CHECK(in_order[0] != in_order[1]);
}
