#include <catch2/catch.hpp>
#include <cmath>

#include "trackcover/eval/montecarlo.hpp"

using namespace trackcover;

TEST_CASE("summaries are the mean and sample SD over conditions", "[montecarlo][summary]") {
  eval::MonteCarloSpec spec;
  spec.planners = {"a"};
  spec.num_targets = 4;
  std::vector<eval::ConditionOutcome> outcomes;
  for (int c = 0; c < 3; ++c) {
    eval::ConditionOutcome o;
    o.condition = c;
    eval::PlannerOutcome p;
    p.planner = "a";
    p.pd_sum = {0.1 * c, 0.2};
    p.objective = 0.5 * (0.1 * c + 0.2);
    p.counts.inside = {static_cast<std::uint64_t>(c), 2};
    p.counts.detected = {static_cast<std::uint64_t>(c), 4};
    p.counts.excess = {0, static_cast<std::uint64_t>(c == 2)};
    p.max_separation_violation = c == 1 ? 3.0 : 0.0;
    o.planners.push_back(p);
    outcomes.push_back(o);
  }
  const auto summaries = eval::Summarise(spec, 2, outcomes);
  REQUIRE(summaries.size() == 1);
  const eval::PlannerSummary& s = summaries[0];
  CHECK(s.analytic.mean[0] == Approx(0.1));
  CHECK(s.analytic.sd[0] == Approx(0.1));  // values 0, 0.1, 0.2
  CHECK(s.analytic.sd[1] == Approx(0.0).margin(1e-15));
  CHECK(s.instant.mean[0] == Approx(0.25));  // counts 0, 1, 2 of 4
  CHECK(s.track_detection_final.mean == 1.0);
  CHECK(s.overcount.mean[1] == Approx(1.0 / 12.0));
  CHECK(s.overlap_conditions == 1);
  CHECK(s.objective.mean == Approx(0.15));
  CHECK(eval::ConditionSeed(10, 5) == 15);
  CHECK(eval::ConditionSeed(~0ULL, 1) == 0);  // wraps, by definition
}

TEST_CASE("the sensor-report figures: median time to first detection, its null rule, keeping",
          "[montecarlo][summary]") {
  const int steps = 10;
  auto record = [](std::vector<std::uint64_t> first, std::vector<std::uint64_t> kept) {
    eval::DetectionRecord r;
    r.first_report = std::move(first);
    r.kept_steps = std::move(kept);
    r.flights = 2;
    r.false_detections = 3;
    return r;
  };
  // Two conditions of four targets: reported at steps 2, 4, 6 and 10; four never.
  const eval::DetectionRecord a = record({2, 0, 6, 0}, {4, 0, 2, 0});
  const eval::DetectionRecord b = record({0, 10, 4, 0}, {0, 0, 6, 0});
  const eval::ReportSummary both = eval::SummariseReports({&a, &b}, steps);
  CHECK(both.detected_by_tf.mean == 0.5);
  CHECK(both.detected_by_tf.sd == 0.0);
  // Half of eight is four: the fourth earliest report, at step 10.
  REQUIRE(both.first_report_median_step.has_value());
  CHECK(*both.first_report_median_step == 10);
  // Kept 4 of 8, 2 of 4 and 6 of 6 steps after the report; the one at Tf has no step left.
  REQUIRE(both.track_keeping_mean.has_value());
  CHECK(*both.track_keeping_mean == Approx((0.5 + 0.5 + 1.0) / 3.0));
  CHECK(both.false_detections_mean == 1.5);
  CHECK(both.reported.mean[1] == 0.125);  // by step 2: one target of eight
  CHECK(both.reported.mean[9] == 0.5);
  // Under half detected: no median (three of eight once the step-10 report is gone).
  const eval::DetectionRecord c = record({0, 0, 4, 0}, {0, 0, 6, 0});
  CHECK_FALSE(eval::SummariseReports({&a, &c}, steps).first_report_median_step.has_value());
  // Odd counts: one of three is under half, two of three is not.
  const eval::DetectionRecord one = record({3, 0, 0}, {0, 0, 0});
  const eval::DetectionRecord two = record({3, 0, 5}, {0, 0, 0});
  CHECK_FALSE(eval::SummariseReports({&one}, steps).first_report_median_step.has_value());
  CHECK(eval::SummariseReports({&two}, steps).first_report_median_step == 5);
  // Nothing reported at all: no keeping figure either.
  const eval::DetectionRecord none = record({0, 0}, {0, 0});
  CHECK_FALSE(eval::SummariseReports({&none}, steps).track_keeping_mean.has_value());
}

TEST_CASE("loop labels: NAME open, NAME:closed closed, in output order", "[montecarlo][summary]") {
  using eval::LoopMode;
  CHECK(eval::LoopLabels({"vim", "grid"}, LoopMode::kOpen) ==
        std::vector<std::string>{"vim", "grid"});
  CHECK(eval::LoopLabels({"vim", "grid"}, LoopMode::kClosed) ==
        std::vector<std::string>{"vim:closed", "grid:closed"});
  const auto both = eval::LoopLabels({"vim", "grid"}, LoopMode::kBoth);
  CHECK(both == std::vector<std::string>{"vim", "vim:closed", "grid", "grid:closed"});
  CHECK(eval::LoopOf(both) == LoopMode::kBoth);
  CHECK(eval::LoopOf({"grid:closed"}) == LoopMode::kClosed);
  CHECK(eval::LoopOf({"grid"}) == LoopMode::kOpen);
  CHECK(eval::ParseLabel("vim:closed").planner == "vim");
  CHECK(eval::ParseLabel("vim:closed").closed);
  CHECK_FALSE(eval::ParseLabel(":closed").closed);  // no planner name before the suffix
  CHECK(eval::ParseLoopMode("both") == LoopMode::kBoth);
  CHECK_THROWS_WITH(eval::ParseLoopMode("Closed"),
                    Catch::Contains("--loop: expected open, closed or both, got 'Closed'"));
  for (LoopMode mode : {LoopMode::kOpen, LoopMode::kClosed, LoopMode::kBoth}) {
    CHECK(eval::ParseLoopMode(eval::LoopModeName(mode)) == mode);
  }
}
