#pragma once
// The text outputs of `trackcover montecarlo`, all regenerated from the journal's records in
// condition order: pd_vs_time.csv, per_condition.csv, detections.csv, report.md and
// summary.json.
#include <string>
#include <vector>

#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::eval {

// Where the time went: per-condition phases are summed over workers and ranks (busy time),
// precompute and output are wall time on rank 0.
struct MonteCarloTiming {
  double wall_seconds = 0.0;        // this invocation, start to finish
  double precompute_seconds = 0.0;  // the shared belief precomputation, once per process
  double output_seconds = 0.0;      // journaling, tables and plots on rank 0
  int evaluated = 0;                // conditions evaluated by this invocation (not resumed)
  int threads = 1;                  // per rank
  int ranks = 1;
};

struct PhaseSeconds {
  double plan = 0.0;
  double fly = 0.0;
  double metrics = 0.0;  // sampling the M tracks and counting them against the flown FoVs
};
PhaseSeconds SumPhases(const std::vector<ConditionOutcome>& outcomes);

std::string PdVsTimeCsv(const sim::Scenario& scenario,
                        const std::vector<PlannerSummary>& summaries);
std::string PerConditionCsv(const MonteCarloSpec& spec,
                            const std::vector<ConditionOutcome>& outcomes);
// One row per planner and condition: the ReportSummary of that condition's targets.
std::string DetectionsCsv(const sim::Scenario& scenario, const MonteCarloSpec& spec,
                          const std::vector<ConditionOutcome>& outcomes);
// summary.json's per-planner keys for the summary's reports, the names (and its
// by_target_group list, when it has one).
void AddReportKeys(sim::JsonObject& json, const sim::Scenario& scenario,
                   const PlannerSummary& summary);
// Fills every summary's by_group: its ReportSummary per target group (`targets:` entry) of
// `scenario`, none for a scenario with one group.
void AddGroupReports(const sim::Scenario& scenario, const MonteCarloSpec& spec,
                     const std::vector<ConditionOutcome>& outcomes,
                     std::vector<PlannerSummary>& summaries);
// report.md's detection section: every planner, each target group's figures, then open and
// closed loop side by side.
std::string DetectionsMarkdown(const sim::Scenario& scenario,
                               const std::vector<PlannerSummary>& summaries);
// `command` reproduces the run (no --threads/--out: they do not change the results).
std::string ReportMarkdown(const sim::Scenario& scenario, const JournalHeader& header,
                           const std::vector<PlannerSummary>& summaries,
                           const std::string& command);
// Byte-identical across runs apart from the values of keys holding "seconds" and the
// "timing" line.
std::string SummaryJson(const sim::Scenario& scenario, const JournalHeader& header,
                        const std::vector<PlannerSummary>& summaries,
                        const std::vector<ConditionOutcome>& outcomes,
                        const MonteCarloTiming& timing);

}  // namespace trackcover::eval
