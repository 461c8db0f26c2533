// RunMonteCarlo (run.hpp): request checks, rank 0's verdict, the schedule, evaluation with
// journaling, and the outputs regenerated from the journal. Each step's own concern lives in
// its own file (run_request.cpp, run_folder.cpp, condition_pool.cpp, outputs.cpp, plots.cpp).
#include "trackcover/eval/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "run_steps.hpp"
#include "trackcover/eval/condition_pool.hpp"
#include "trackcover/eval/plots.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::eval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

JournalHeader MakeHeader(const MonteCarloRequest& request) {
  JournalHeader header;
  header.scenario_name = request.scenario.name;
  header.scenario_hash = request.scenario_hash;
  header.spec.planners = LoopLabels(request.planners, request.loop);
  header.spec.num_conditions = request.num_conditions;
  header.spec.num_targets = request.num_targets;
  header.spec.targets_per_mission = request.scenario.NumTargets();
  header.spec.base_seed = request.scenario.seed;
  header.conditions = request.conditions;
  if (header.conditions.empty()) {
    for (int c = 0; c < request.num_conditions; ++c) header.conditions.push_back(c);
  }
  header.num_steps = request.scenario.NumSteps();
  return header;
}

// The command that reproduces the run (no --threads/--out: they do not change the results).
// Words a shell would split or expand (a space, a quote, a '$' in the path) are quoted.
std::string CanonicalCommand(const MonteCarloRequest& request, const JournalHeader& header) {
  std::string planners;
  for (const std::string& p : request.planners) planners += (planners.empty() ? "" : ",") + p;
  std::string command = "trackcover montecarlo " + sim::ShellWord(request.scenario_file) +
                        " --planners " + sim::ShellWord(planners) + " --initial-conditions " +
                        std::to_string(header.spec.num_conditions) + " --targets " +
                        std::to_string(header.spec.num_targets) + " --seed " +
                        std::to_string(header.spec.base_seed);
  if (!request.conditions_text.empty()) {
    command += " --conditions " + sim::ShellWord(request.conditions_text);
  }
  if (request.loop != LoopMode::kOpen) command += " --loop " + LoopModeName(request.loop);
  return command;
}

// Rank 0 prepares the folder; its verdict reaches every rank, so a refused run stops everywhere.
SetupVerdict AgreeOnSetup(const MonteCarloRequest& request, const JournalHeader& header,
                          Transport& transport, std::optional<RootSetup>& setup) {
  if (!transport.root()) {
    const SetupVerdict verdict = transport.ShareVerdict({});
    if (verdict.status == SetupVerdict::Status::kRefused) {
      throw sim::InputError("rank " + std::to_string(transport.rank()) +
                            ": rank 0 refused the run");
    }
    if (verdict.status == SetupVerdict::Status::kFailed) {
      throw std::runtime_error("rank 0 failed to set up the run");
    }
    return verdict;
  }
  SetupVerdict verdict;
  try {
    setup.emplace(PrepareRunFolder(request, header));
  } catch (const sim::InputError&) {
    transport.ShareVerdict({SetupVerdict::Status::kRefused, {}});
    throw;
  } catch (const std::exception&) {
    transport.ShareVerdict({SetupVerdict::Status::kFailed, {}});
    throw;
  }
  verdict.todo = setup->todo;
  return transport.ShareVerdict(verdict);
}

// Round-robin over ranks: this rank's share of the conditions left.
std::vector<int> ShareOf(const std::vector<int>& todo, const Transport& transport) {
  std::vector<int> mine;
  for (std::size_t j = 0; j < todo.size(); ++j) {
    if (static_cast<int>(j % static_cast<std::size_t>(transport.size())) == transport.rank()) {
      mine.push_back(todo[j]);
    }
  }
  return mine;
}

// Rank 0: journals its own workers' conditions and every other rank's as they arrive.
void CollectConditions(ConditionPool& pool, Transport& transport, RootSetup& setup,
                       std::size_t total, MonteCarloTiming& timing,
                       const ProgressCallback& progress) {
  long done = static_cast<long>(setup.already);
  const auto report = [&] {
    if (progress) progress(done, static_cast<long>(total));
  };
  report();
  auto journal = [&](const std::string& payload) {
    const auto start = Clock::now();
    setup.journal->Append(RecordKind::kCondition, payload);
    timing.output_seconds += SecondsSince(start);
    ++done;
    report();
  };
  int ranks_done = 0;
  const auto wait = std::chrono::milliseconds(transport.size() > 1 ? 5 : 1000);
  while (!pool.Exhausted() || ranks_done < transport.size() - 1) {
    if (auto outcome = pool.Next(wait)) journal(EncodeCondition(*outcome));
    while (auto message = transport.Poll()) {
      if (message->done) {
        ++ranks_done;
      } else {
        DecodeCondition(message->payload);  // a malformed record fails here, loudly
        journal(message->payload);
      }
    }
  }
}

// Regenerates every output from the journal alone, in condition order.
void WriteOutputs(const MonteCarloRequest& request, const JournalHeader& header,
                  Clock::time_point run_start, Clock::time_point output_start,
                  MonteCarloResult& result) {
  const fs::path& out = request.out;
  const sim::Scenario& scenario = request.scenario;
  MonteCarloTiming& timing = result.timing;
  JournalContents contents = ReadJournal(out / kJournalFile);
  std::vector<ConditionOutcome>& outcomes = contents.conditions;
  std::sort(outcomes.begin(), outcomes.end(),
            [](const auto& a, const auto& b) { return a.condition < b.condition; });
  std::vector<int> present;
  for (const ConditionOutcome& c : outcomes) present.push_back(c.condition);
  if (present != header.conditions) {
    throw std::runtime_error("the journal does not hold every condition of the run");
  }
  result.summaries = Summarise(header.spec, header.num_steps, outcomes);
  AddGroupReports(scenario, header.spec, outcomes, result.summaries);
  const std::vector<PlannerSummary>& summaries = result.summaries;
  // Every text is built before any file is written, so a non-finite value writes nothing;
  // summary.json is built once here for that check and again, with the final timing, last.
  const auto summary_json = [&] {
    return sim::BuildOutput(out / "summary.json", [&] {
      return SummaryJson(scenario, header, summaries, outcomes, timing);
    });
  };
  const std::string pd =
      sim::BuildOutput(out / "pd_vs_time.csv", [&] { return PdVsTimeCsv(scenario, summaries); });
  const std::string per_condition = sim::BuildOutput(
      out / "per_condition.csv", [&] { return PerConditionCsv(header.spec, outcomes); });
  const std::string detections = sim::BuildOutput(
      out / "detections.csv", [&] { return DetectionsCsv(scenario, header.spec, outcomes); });
  const std::string report = sim::BuildOutput(out / "report.md", [&] {
    return ReportMarkdown(scenario, header, summaries, CanonicalCommand(request, header));
  });
  summary_json();
  const MonteCarloPlots plots =
      request.plots ? BuildMonteCarloPlots(out, scenario, header, summaries, outcomes.front())
                    : MonteCarloPlots{};
  sim::WriteFileAtomically(out / "pd_vs_time.csv", pd);
  sim::WriteFileAtomically(out / "per_condition.csv", per_condition);
  sim::WriteFileAtomically(out / "detections.csv", detections);
  sim::WriteFileAtomically(out / "report.md", report);
  if (request.plots) WriteMonteCarloPlots(out, plots);
  timing.output_seconds += SecondsSince(output_start);
  timing.wall_seconds = SecondsSince(run_start);
  // Last, so a complete summary.json means a complete run.
  sim::WriteFileAtomically(out / "summary.json", summary_json());
  result.phases = SumPhases(outcomes);
}

}  // namespace

MonteCarloResult RunMonteCarlo(const MonteCarloRequest& request,
                               const planners::PlannerRegistry& registry, Transport& transport,
                               const ProgressCallback& progress) {
  const auto run_start = Clock::now();
  const sim::Scenario& scenario = request.scenario;
  MonteCarloResult result;
  result.root = transport.root();
  result.header = MakeHeader(request);
  const JournalHeader& header = result.header;
  // Bad parameters, sizes and starts exit 2 up front, with the checks `validate` makes.
  planners::PreflightOptions preflight;
  preflight.threads = request.threads;
  for (const std::string& label : header.spec.planners) {
    planners::CheckBeforeWork(registry, LabelScenario(scenario, registry, label, scenario.seed),
                              preflight);
  }
  CheckMonteCarloSize(scenario, header, request.threads);
  if (request.plots) CheckGnuplotAvailable();

  std::optional<RootSetup> setup;
  const SetupVerdict verdict = AgreeOnSetup(request, header, transport, setup);
  const std::vector<int> mine = ShareOf(verdict.todo, transport);

  MonteCarloTiming& timing = result.timing;
  timing.ranks = transport.size();
  timing.evaluated = static_cast<int>(verdict.todo.size());
  timing.threads = request.threads > 0
                       ? request.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                         std::max(1, transport.ranks_on_this_node()));
  const planners::PlanningContext context(scenario, timing.threads);
  try {
    if (!mine.empty()) {
      // Built once, before the workers start, so it is counted once and apart.
      const auto precompute_start = Clock::now();
      context.WorldStepCoverage();
      timing.precompute_seconds = SecondsSince(precompute_start);
    }
    ConditionPool pool(context, registry, header.spec, mine, timing.threads);
    if (!transport.root()) {
      while (!pool.Exhausted()) {
        if (auto outcome = pool.Next(std::chrono::milliseconds(1000))) {
          transport.SendRecord(EncodeCondition(*outcome));
        }
      }
      transport.SendDone();
      transport.Finalize();
      return result;
    }
    CollectConditions(pool, transport, *setup, header.conditions.size(), timing, progress);
  } catch (const std::exception& e) {
    if (transport.size() > 1) {  // the other ranks would wait forever
      std::fprintf(stderr, "internal error (rank %d): %s\n", transport.rank(), e.what());
      transport.Abort(1);
    }
    throw;
  }
  transport.Finalize();  // before gnuplot: no fork while MPI is live
  WriteOutputs(request, header, run_start, Clock::now(), result);
  return result;
}

}  // namespace trackcover::eval
