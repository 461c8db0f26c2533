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
