#pragma once
// A whole Monte-Carlo run into an output folder, as `trackcover montecarlo` makes it: the
// request is checked up front (planners, parameters, sizes, gnuplot), rank 0 prepares the
// folder and the journal (or resumes it), the conditions left are shared round-robin over the
// transport's ranks and evaluated on each rank's worker threads, every finished condition is
// journaled (fsynced) on rank 0, and every output is then regenerated from the journal alone in
// condition order, so the bytes depend on neither threads, ranks nor interruptions
// (docs/montecarlo.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "trackcover/eval/journal.hpp"
#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/eval/outputs.hpp"
#include "trackcover/eval/transport.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::eval {

struct MonteCarloRequest {
  sim::Scenario scenario;             // its seed is the base seed
  std::uint64_t scenario_hash = 0;    // Fnv1a64 of the scenario file's bytes (--resume checks it)
  std::string scenario_file;          // as given, for report.md's command
  std::vector<std::string> planners;  // registry names; the run's labels are LoopLabels(., loop)
  LoopMode loop = LoopMode::kOpen;
  int num_conditions = 100;
  int num_targets = 1000;
  std::vector<int> conditions;  // the subset to evaluate, ascending; empty: all
  std::string conditions_text;  // the subset as the user wrote it ("" for all), for report.md
  std::filesystem::path out;
  bool resume = false;
  bool force = false;
  bool plots = true;
  int threads = 0;  // per rank; 0: this machine's cores shared by its ranks
};

// Done conditions so far, of all the run's; called on rank 0 as each is journaled.
using ProgressCallback = std::function<void(long done, long total)>;

struct MonteCarloResult {
  bool root = true;  // false on ranks other than 0, which write nothing and keep no summaries
  JournalHeader header;
  std::vector<PlannerSummary> summaries;
  MonteCarloTiming timing;
  PhaseSeconds phases;
};

// Throws sim::InputError (or sim::ScenarioError) for a request refused up front or a folder
// that cannot be used, on every rank.
MonteCarloResult RunMonteCarlo(const MonteCarloRequest& request,
                               const planners::PlannerRegistry& registry, Transport& transport,
                               const ProgressCallback& progress = {});

// Refuses (sim::InputError) a run of `header`'s conditions, planners and tracks on `threads`
// workers per rank (0: all cores) that would need more time or memory than sim::limits allow.
void CheckMonteCarloSize(const sim::Scenario& scenario, const JournalHeader& header, int threads);

// "vim,greedy" or "all" -> registry names in order; unknown or repeated names throw
// sim::InputError naming `option`.
std::vector<std::string> ParsePlannerList(const std::string& list,
                                          const planners::PlannerRegistry& registry,
                                          const std::string& option = "--planners");
// "0-9,17,42" -> ascending, distinct indices in [0, n); "" -> all of them.
std::vector<int> ParseConditionList(const std::string& text, int n,
                                    const std::string& option = "--conditions");

}  // namespace trackcover::eval
