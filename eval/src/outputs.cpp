#include "trackcover/eval/outputs.hpp"

#include <cstdio>

#include "trackcover/sim/output_files.hpp"

namespace trackcover::eval {
namespace {

using sim::FormatNumber;

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string MeanSd(const Stat& stat, int decimals = 4) {
  return Fixed(stat.mean, decimals) + " ± " + Fixed(stat.sd, decimals);
}

struct NamedBand {
  const char* metric;
  const Band PlannerSummary::*band;
};
constexpr NamedBand kBands[] = {{"analytic", &PlannerSummary::analytic},
                                {"instant", &PlannerSummary::instant},
                                {"track_detection", &PlannerSummary::track_detection},
                                {"overcount", &PlannerSummary::overcount}};

}  // namespace

PhaseSeconds SumPhases(const std::vector<ConditionOutcome>& outcomes) {
  PhaseSeconds phases;
  for (const ConditionOutcome& c : outcomes) {
    phases.metrics += c.track_seconds;
    for (const PlannerOutcome& p : c.planners) {
      phases.plan += p.plan_seconds;
      phases.fly += p.fly_seconds;
      phases.metrics += p.metric_seconds;
    }
  }
  return phases;
}

std::string PdVsTimeCsv(const sim::Scenario& scenario,
                        const std::vector<PlannerSummary>& summaries) {
  std::string out = "planner,t,metric,mean,sd\n";
  for (const PlannerSummary& s : summaries) {
    for (const NamedBand& named : kBands) {
      const Band& band = s.*named.band;
      for (std::size_t k = 0; k < band.mean.size(); ++k) {
        out += s.planner + "," +
               FormatNumber(scenario.TimeAt(static_cast<int>(k) + 1), "column 't'") + "," +
               named.metric + "," + FormatNumber(band.mean[k], "column 'mean'") + "," +
               FormatNumber(band.sd[k], "column 'sd'") + "\n";
      }
    }
  }
  return out;
}

std::string PerConditionCsv(const MonteCarloSpec& spec,
                            const std::vector<ConditionOutcome>& outcomes) {
  std::string out =
      "planner,condition,seed,objective,instant_mean,track_detection_final,overcount_mean,"
      "max_separation_violation,contact_events\n";
  const double m = static_cast<double>(spec.Tracks());
  for (std::size_t p = 0; p < spec.planners.size(); ++p) {
    for (const ConditionOutcome& c : outcomes) {
      const PlannerOutcome& o = c.planners[p];
      double inside = 0.0;
      double excess = 0.0;
      for (std::size_t k = 0; k < o.counts.inside.size(); ++k) {
        inside += static_cast<double>(o.counts.inside[k]) / m;
        excess += static_cast<double>(o.counts.excess[k]) / m;
      }
      const double steps = static_cast<double>(std::max<std::size_t>(1, o.counts.inside.size()));
      const double final_detection =
          o.counts.detected.empty() ? 0.0 : static_cast<double>(o.counts.detected.back()) / m;
      out += o.planner + "," + std::to_string(c.condition) + "," + std::to_string(c.seed) + "," +
             FormatNumber(o.objective, "column 'objective'") + "," +
             FormatNumber(inside / steps, "column 'instant_mean'") + "," +
             FormatNumber(final_detection, "column 'track_detection_final'") + "," +
             FormatNumber(excess / steps, "column 'overcount_mean'") + "," +
             FormatNumber(o.max_separation_violation, "column 'max_separation_violation'") + "," +
             std::to_string(o.contact_events) + "\n";
    }
  }
  return out;
}

std::string ReportMarkdown(const sim::Scenario& scenario, const JournalHeader& header,
                           const std::vector<PlannerSummary>& summaries,
                           const std::string& command) {
  const MonteCarloSpec& spec = header.spec;
  const int n = static_cast<int>(header.conditions.size());
  // One line of valid UTF-8 whatever the name holds: a newline would end the heading.
  std::string out = "# Monte-Carlo evaluation: " + sim::OneLine(scenario.name) + "\n\n";
  out += std::to_string(n) + " initial conditions";
  if (n != spec.num_conditions) out += " (a subset of " + std::to_string(spec.num_conditions) + ")";
  out += ", sensor starts uniform in the region; condition c uses seed " +
         std::to_string(spec.base_seed) + " + c for its starts, its " +
         std::to_string(spec.num_targets) +
         " sampled target tracks and the planners' randomness. Every planner flies each "
         "condition once with no target (all of them ignore detections), and the flown "
         "trajectories are measured against the condition's tracks.";
  if (LoopOf(spec.planners) != LoopMode::kOpen) {
    out +=
        " A planner labelled NAME:closed flies in the closed loop instead, reacting to the "
        "sensors' reports: each track is its own mission with that target in the world, and its "
        "figures are over the missions (J and sum_i P_d their means under the prior).";
  }
  out += "\n\n";
  out += "```sh\n" + command + "\n```\n\n";
  out += "Mean ± SD over the conditions:\n\n";
  out +=
      "| planner | J = mean over t of sum_i P_d (eq. 15, analytic) | inside some FoV at t "
      "(empirical, mean over t) | track detected by Tf | eq. 15 overcount (mean over t) | "
      "conditions with FoV overlap |\n";
  out += "|---|---|---|---|---|---|\n";
  for (const PlannerSummary& s : summaries) {
    out += "| " + s.planner + " | " + MeanSd(s.objective) + " | " + MeanSd(s.instant_average) +
           " | " + MeanSd(s.track_detection_final) + " | " + Fixed(s.overcount_average.mean, 5) +
           " | " + std::to_string(s.overlap_conditions) + " of " + std::to_string(n) + " |\n";
  }
  // Which planner leads metric 1 at each step: the paper's claim is about the whole interval.
  if (summaries.size() > 1 && !summaries[0].analytic.mean.empty()) {
    const std::size_t steps = summaries[0].analytic.mean.size();
    std::vector<int> leads(summaries.size(), 0);
    for (std::size_t k = 0; k < steps; ++k) {
      std::size_t best = 0;
      for (std::size_t p = 1; p < summaries.size(); ++p) {
        if (summaries[p].analytic.mean[k] > summaries[best].analytic.mean[k]) best = p;
      }
      ++leads[best];
    }
    out += "\nShare of the " + std::to_string(steps) +
           " time steps at which each planner has the highest mean sum_i P_d: ";
    for (std::size_t p = 0; p < summaries.size(); ++p) {
      out += (p > 0 ? ", " : "") + summaries[p].planner + " " +
             Fixed(100.0 * leads[p] / static_cast<double>(steps), 1) + "%";
    }
    out += ".\n";
  }
  out +=
      "\nThe empirical fraction of tracks inside some FoV equals sum_i P_d in expectation only "
      "where the FoVs do not overlap; the overcount column is the mean over tracks of (number of "
      "FoVs holding the track - 1), which eq. 15 adds on top of the union.\n\n";
  out += "Figures: `fig8.png` (mean and mean ± 3 SD over the conditions), `fig7.png` (condition " +
         std::to_string(header.conditions.empty() ? 0 : header.conditions.front()) +
         " alone). Data: `pd_vs_time.csv`, `per_condition.csv`, `summary.json`.\n";
  out += DetectionsMarkdown(scenario, summaries);
  return out;
}

std::string SummaryJson(const sim::Scenario& scenario, const JournalHeader& header,
                        const std::vector<PlannerSummary>& summaries,
                        const std::vector<ConditionOutcome>& outcomes,
                        const MonteCarloTiming& timing) {
  const MonteCarloSpec& spec = header.spec;
  sim::JsonObject json;
  json.Add("scenario", scenario.name);
  std::string names = "[";
  for (std::size_t p = 0; p < spec.planners.size(); ++p) {
    names += (p > 0 ? ", " : "") + sim::JsonQuote(spec.planners[p]);
  }
  json.AddRaw("planner_order", names + "]");
  json.Add("initial_conditions", spec.num_conditions);
  json.Add("conditions_evaluated", static_cast<int>(header.conditions.size()));
  json.Add("targets", spec.num_targets);
  json.Add("seed", static_cast<unsigned long long>(spec.base_seed));
  json.Add("condition_seed", "seed + condition");
  json.Add("steps", header.num_steps);
  json.Add("t0", scenario.t0);
  json.Add("tf", scenario.tf);
  json.Add("loop", LoopModeName(LoopOf(spec.planners)));
  json.Add("motion",
           "shared: each (condition, planner) flown once with no target, then measured against "
           "the condition's tracks (planners ignore detections)");
  if (LoopOf(spec.planners) != LoopMode::kOpen) {
    json.Add("closed_loop_motion",
             "NAME:closed: each (condition, track) flown as its own mission with that target in "
             "the world, the planner reacting to the sensors' reports");
  }
  // One line per planner, so a diff shows which planner changed.
  std::string per_planner = "{";
  for (std::size_t p = 0; p < summaries.size(); ++p) {
    const PlannerSummary& s = summaries[p];
    sim::JsonObject o;
    o.Add("objective_mean", s.objective.mean);
    o.Add("objective_sd", s.objective.sd);
    o.Add("instant_mean", s.instant_average.mean);
    o.Add("instant_sd", s.instant_average.sd);
    o.Add("track_detection_mean", s.track_detection_final.mean);
    o.Add("track_detection_sd", s.track_detection_final.sd);
    o.Add("overcount_mean", s.overcount_average.mean);
    o.Add("loop", ParseLabel(s.planner).closed ? "closed" : "open");
    AddReportKeys(o, scenario, s);
    o.Add("overlap_conditions", s.overlap_conditions);
    o.Add("max_separation_violation", s.max_separation_violation);
    o.Add("plan_seconds_mean", s.plan_seconds_mean);
    o.Add("fly_seconds_mean", s.fly_seconds_mean);
    o.Add("metric_seconds_mean", s.metric_seconds_mean);
    per_planner +=
        std::string(p > 0 ? "," : "") + "\n    " + sim::JsonQuote(s.planner) + ": " + o.Text(false);
  }
  per_planner += summaries.empty() ? "}" : "\n  }";
  json.AddRaw("planners", per_planner);

  const PhaseSeconds phases = SumPhases(outcomes);
  const double busy =
      timing.precompute_seconds + phases.plan + phases.fly + phases.metrics + timing.output_seconds;
  auto share = [busy](double seconds) { return busy > 0.0 ? seconds / busy : 0.0; };
  sim::JsonObject phase_seconds;
  phase_seconds.Add("precompute", timing.precompute_seconds)
      .Add("plan", phases.plan)
      .Add("fly", phases.fly)
      .Add("metrics", phases.metrics)
      .Add("output", timing.output_seconds);
  sim::JsonObject phase_share;
  phase_share.Add("precompute", share(timing.precompute_seconds))
      .Add("plan", share(phases.plan))
      .Add("fly", share(phases.fly))
      .Add("metrics", share(phases.metrics))
      .Add("output", share(timing.output_seconds));
  sim::JsonObject timing_json;
  timing_json.Add("wall_seconds", timing.wall_seconds)
      .Add("conditions_evaluated_now", timing.evaluated)
      .Add("conditions_per_second",
           timing.wall_seconds > 0.0 ? timing.evaluated / timing.wall_seconds : 0.0)
      .Add("threads", timing.threads)
      .Add("ranks", timing.ranks)
      .Add("phase_seconds", phase_seconds)
      .Add("phase_share", phase_share);
  json.Add("timing", timing_json);
  return json.Text();
}

}  // namespace trackcover::eval
