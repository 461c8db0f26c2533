// The sensor-report figures (DetectionRecord, issue 20) in the text outputs: detections.csv, the
// per-planner keys of summary.json and report.md's detection section with open and closed loop
// side by side.
#include <cstdio>

#include "trackcover/eval/outputs.hpp"
#include "trackcover/sim/output_files.hpp"

namespace trackcover::eval {
namespace {

using sim::FormatNumber;

std::string Fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::optional<double> MedianTime(const sim::Scenario& scenario, const ReportSummary& reports) {
  if (!reports.first_report_median_step) return std::nullopt;
  return scenario.TimeAt(*reports.first_report_median_step) - scenario.t0;
}

std::string Cell(std::optional<double> value, const std::string& what) {
  return value ? FormatNumber(*value, what) : std::string();
}

std::string Shown(std::optional<double> value, int decimals, const std::string& unit = "") {
  return value ? Fixed(*value, decimals) + unit : std::string("n/a");
}

// The summary of `label`'s open-loop partner among `summaries` (nullptr when the run has none).
const PlannerSummary* Partner(const std::vector<PlannerSummary>& summaries,
                              const std::string& planner, bool closed) {
  for (const PlannerSummary& s : summaries) {
    const PlannerLabel label = ParseLabel(s.planner);
    if (label.planner == planner && label.closed == closed) return &s;
  }
  return nullptr;
}

// Planner p's figures per target group.
std::vector<ReportSummary> GroupReports(const sim::Scenario& scenario, const MonteCarloSpec& spec,
                                        const std::vector<ConditionOutcome>& outcomes,
                                        std::size_t planner) {
  std::vector<ReportSummary> groups;
  if (scenario.targets.size() < 2) return groups;
  for (std::size_t g = 0; g < scenario.targets.size(); ++g) {
    std::vector<DetectionRecord> records;
    for (const ConditionOutcome& c : outcomes) {
      const DetectionRecord& all = c.planners[planner].detections;
      DetectionRecord group;  // its targets only; false alarms belong to no target
      group.flights = all.flights;
      for (std::size_t i = 0; i < all.first_report.size(); ++i) {
        const int target = static_cast<int>(i % static_cast<std::size_t>(spec.targets_per_mission));
        if (scenario.GroupOfTarget(target) != static_cast<int>(g)) continue;
        group.first_report.push_back(all.first_report[i]);
        group.kept_steps.push_back(all.kept_steps[i]);
      }
      records.push_back(std::move(group));
    }
    std::vector<const DetectionRecord*> pointers;
    for (const DetectionRecord& r : records) pointers.push_back(&r);
    groups.push_back(SummariseReports(pointers, scenario.NumSteps()));
  }
  return groups;
}

// summary.json's "by_target_group" list.
std::string GroupReportsJson(const sim::Scenario& scenario,
                             const std::vector<ReportSummary>& groups) {
  std::string out = "[";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    sim::JsonObject o;
    o.Add("group", static_cast<int>(g));
    o.Add("count", scenario.targets[g].count);
    o.Add("detected_by_tf_mean", groups[g].detected_by_tf.mean);
    o.Add("time_to_first_detection_median", MedianTime(scenario, groups[g]));
    o.Add("track_keeping_mean", groups[g].track_keeping_mean);
    out += (g > 0 ? ", " : "") + o.Text(false);
  }
  return out + "]";
}

}  // namespace

void AddGroupReports(const sim::Scenario& scenario, const MonteCarloSpec& spec,
                     const std::vector<ConditionOutcome>& outcomes,
                     std::vector<PlannerSummary>& summaries) {
  for (std::size_t p = 0; p < summaries.size(); ++p) {
    summaries[p].by_group = GroupReports(scenario, spec, outcomes, p);
  }
}

void AddReportKeys(sim::JsonObject& json, const sim::Scenario& scenario,
                   const PlannerSummary& summary) {
  const ReportSummary& reports = summary.reports;
  json.Add("detected_by_tf_mean", reports.detected_by_tf.mean);
  json.Add("detected_by_tf_sd", reports.detected_by_tf.sd);
  json.Add("time_to_first_detection_median", MedianTime(scenario, reports));
  json.Add("track_keeping_mean", reports.track_keeping_mean);
  json.Add("false_detections_mean", reports.false_detections_mean);
  if (!summary.by_group.empty()) {
    json.AddRaw("by_target_group", GroupReportsJson(scenario, summary.by_group));
  }
}

std::string DetectionsCsv(const sim::Scenario& scenario, const MonteCarloSpec& spec,
                          const std::vector<ConditionOutcome>& outcomes) {
  std::string out =
      "planner,condition,seed,detected_by_tf,time_to_first_detection_median,track_keeping_mean,"
      "false_detections_mean\n";
  const int steps = scenario.NumSteps();
  for (std::size_t p = 0; p < spec.planners.size(); ++p) {
    for (const ConditionOutcome& c : outcomes) {
      const PlannerOutcome& o = c.planners[p];
      const ReportSummary r = SummariseReports({&o.detections}, steps);
      out += o.planner + "," + std::to_string(c.condition) + "," + std::to_string(c.seed) + "," +
             FormatNumber(r.detected_by_tf.mean, "column 'detected_by_tf'") + "," +
             Cell(MedianTime(scenario, r), "column 'time_to_first_detection_median'") + "," +
             Cell(r.track_keeping_mean, "column 'track_keeping_mean'") + "," +
             FormatNumber(r.false_detections_mean, "column 'false_detections_mean'") + "\n";
    }
  }
  return out;
}

std::string DetectionsMarkdown(const sim::Scenario& scenario,
                               const std::vector<PlannerSummary>& summaries) {
  std::string out =
      "\n## Detections\n\nWhat the sensors reported of each target (a target is detected when "
      "a sensor reports it; track keeping is the fraction of the steps after its first report "
      "with the target inside some FoV; the median time counts undetected targets as never, "
      "n/a when fewer than half were detected):\n\n"
      "| planner | loop | detected by Tf (mean ± SD) | median time to first detection | track "
      "keeping | false detections per flight |\n|---|---|---|---|---|---|\n";
  for (const PlannerSummary& s : summaries) {
    const PlannerLabel label = ParseLabel(s.planner);
    const ReportSummary& r = s.reports;
    out += "| " + s.planner + " | " + (label.closed ? "closed" : "open") + " | " +
           Fixed(r.detected_by_tf.mean, 4) + " ± " + Fixed(r.detected_by_tf.sd, 4) + " | " +
           Shown(MedianTime(scenario, r), 2, " s") + " | " + Shown(r.track_keeping_mean, 4) +
           " | " + Fixed(r.false_detections_mean, 3) + " |\n";
  }
  // Several target models: each group's figures (the rows above are their count-weighted means).
  if (!summaries.empty() && !summaries.front().by_group.empty()) {
    out +=
        "\nPer target group (`targets:` entry g, its count per mission):\n\n"
        "| planner | group | count | detected by Tf | median time to first detection | track "
        "keeping |\n|---|---|---|---|---|---|\n";
    for (const PlannerSummary& s : summaries) {
      for (std::size_t g = 0; g < s.by_group.size(); ++g) {
        const ReportSummary& r = s.by_group[g];
        out += "| " + s.planner + " | " + std::to_string(g) + " | " +
               std::to_string(scenario.targets[g].count) + " | " + Fixed(r.detected_by_tf.mean, 4) +
               " | " + Shown(MedianTime(scenario, r), 2, " s") + " | " +
               Shown(r.track_keeping_mean, 4) + " |\n";
      }
    }
  }
  // Open and closed loop of one planner side by side, where the run has both.
  std::string pairs;
  for (const PlannerSummary& s : summaries) {
    const PlannerLabel label = ParseLabel(s.planner);
    if (label.closed) continue;
    const PlannerSummary* closed = Partner(summaries, label.planner, true);
    if (closed == nullptr) continue;
    const ReportSummary& o = s.reports;
    const ReportSummary& c = closed->reports;
    const std::string ratio =
        o.track_keeping_mean && c.track_keeping_mean && *o.track_keeping_mean > 0.0
            ? Fixed(*c.track_keeping_mean / *o.track_keeping_mean, 2)
            : std::string("n/a");
    pairs += "| " + label.planner + " | " + Fixed(o.detected_by_tf.mean, 4) + " | " +
             Fixed(c.detected_by_tf.mean, 4) + " | " + Shown(MedianTime(scenario, o), 2, " s") +
             " | " + Shown(MedianTime(scenario, c), 2, " s") + " | " +
             Shown(o.track_keeping_mean, 4) + " | " + Shown(c.track_keeping_mean, 4) + " | " +
             ratio + " |\n";
  }
  if (!pairs.empty()) {
    out +=
        "\nOpen and closed loop side by side (figure: `fig_loop.png`):\n\n"
        "| planner | detected by Tf, open | closed | median time to first detection, open | "
        "closed | track keeping, open | closed | keeping closed / open |\n"
        "|---|---|---|---|---|---|---|---|\n" +
        pairs;
  }
  return out;
}

}  // namespace trackcover::eval
