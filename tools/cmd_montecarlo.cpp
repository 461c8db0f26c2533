// `trackcover montecarlo FILE`: Section V's evaluation. N initial conditions x the chosen
// planners, each measured against M sampled tracks; results stream into an fsynced journal as
// conditions finish, and every output is regenerated from the journal in condition order, so
// the bytes do not depend on --threads, on MPI ranks or on interruptions (docs/montecarlo.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "montecarlo_mpi.hpp"
#include "montecarlo_outputs.hpp"
#include "montecarlo_plots.hpp"
#include "montecarlo_pool.hpp"
#include "progress.hpp"
#include "trackcover/planners/montecarlo.hpp"
#include "trackcover/planners/montecarlo_journal.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kJournal = "journal.tcmj";
// Everything a run writes besides the journal (DIR and DIR/plots): --force removes these,
// --resume removes their leftover temporaries. Nothing else in DIR is ever touched.
constexpr const char* kOutputs[] = {"pd_vs_time.csv", "per_condition.csv", "summary.json",
                                    "report.md",      "fig8.png",          "fig7.png"};
constexpr const char* kPlotFiles[] = {"fig8.csv", "fig8.gp", "fig7.csv", "fig7.gp"};

// Sampled track positions of one run, conditions x planners x M x (K + 1): each is drawn and
// tested against every FoV, ~20 ns on this machine, so 10^11 is about half an hour per core.
constexpr double kMaxTrackSteps = 1e11;
// Plans of one run, conditions x planners: vim takes seconds per plan on paper_fig5, so 10^5
// is days even when most planners are cheap.
constexpr double kMaxPlans = 1e5;
// Bytes per planner, condition and step of the outcomes kept for the outputs (counts and P_d
// sums), and per sampled track and step of one worker's track table.
constexpr double kOutcomeStepBytes = 40;
constexpr double kTrackStepBytes = 16;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::vector<std::string> ParsePlanners(const std::string& list,
                                       const planners::PlannerRegistry& registry) {
  if (list == "all") return registry.Names();
  std::vector<std::string> names;
  std::string known;
  for (const std::string& name : registry.Names()) known += (known.empty() ? "" : ", ") + name;
  for (const std::string& name : SplitCommas(list)) {
    if (registry.Find(name) == nullptr) {
      throw UsageError("--planners: unknown planner '" + name + "'; registered: " + known +
                       " (or 'all')");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw UsageError("--planners: '" + name + "' is listed twice");
    }
    names.push_back(name);
  }
  return names;
}

// "0-9,17,42" -> ascending, distinct indices in [0, n).
std::vector<int> ParseConditions(const std::string& text, int n) {
  std::vector<int> all(n);
  for (int c = 0; c < n; ++c) all[c] = c;
  if (text.empty()) return all;
  std::set<int> chosen;
  auto parse = [&](const std::string& s) {
    std::size_t used = 0;
    int value = -1;
    try {
      value = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || s.empty() || value < 0 || value >= n) {
      throw UsageError("--conditions: '" + s + "' is not a condition index in 0.." +
                       std::to_string(n - 1));
    }
    return value;
  };
  for (const std::string& part : SplitCommas(text)) {
    const std::size_t dash = part.find('-');
    const int lo = parse(dash == std::string::npos ? part : part.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : parse(part.substr(dash + 1));
    if (hi < lo) throw UsageError("--conditions: empty range '" + part + "'");
    for (int c = lo; c <= hi; ++c) chosen.insert(c);
  }
  return {chosen.begin(), chosen.end()};
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string JoinInts(const std::vector<int>& values) {
  // Appends only: GCC 12 at -O3 gives a false -Wrestrict on `"," + std::to_string(v)`.
  std::string out;
  for (int v : values) {
    if (!out.empty()) out += ',';
    out += std::to_string(v);
  }
  return out;
}

std::string CanonicalCommand(const MonteCarloOptions& options,
                             const planners::JournalHeader& header) {
  std::string planners;
  for (const std::string& p : header.spec.planners) planners += (planners.empty() ? "" : ",") + p;
  std::string command = "trackcover montecarlo " + options.file + " --planners " + planners +
                        " --initial-conditions " + std::to_string(header.spec.num_conditions) +
                        " --targets " + std::to_string(header.spec.num_targets) + " --seed " +
                        std::to_string(header.spec.base_seed);
  if (!options.subset.empty()) command += " --conditions " + options.subset;
  return command;
}

bool IsLeftover(const std::string& name) {
  return name.find(".tmp.") != std::string::npos ||
         (name.size() > 5 && name.compare(name.size() - 5, 5, ".part") == 0);
}

// A kill during the output phase can leave WriteFileAtomically's or gnuplot's temporaries.
void RemoveLeftovers(const fs::path& dir) {
  for (const fs::path& d : {dir, dir / "plots"}) {
    if (!fs::is_directory(d)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(d)) {
      if (entry.is_regular_file() && IsLeftover(entry.path().filename().string())) {
        fs::remove(entry.path());
      }
    }
  }
}

void RemovePreviousRun(const fs::path& dir) {
  fs::remove(dir / kJournal);
  for (const char* name : kOutputs) fs::remove(dir / name);
  for (const char* name : kPlotFiles) fs::remove(dir / "plots" / name);
  RemoveLeftovers(dir);
}

// Rank 0 only: the output directory and the journal, and which conditions are left to do.
struct RootSetup {
  std::optional<planners::JournalWriter> journal;
  std::vector<int> todo;
  std::size_t already = 0;
};

RootSetup PrepareRoot(const MonteCarloOptions& options, const fs::path& out,
                      const planners::JournalHeader& header) {
  RootSetup setup;
  const fs::path journal = out / kJournal;
  if (options.resume) {
    if (!fs::exists(journal)) {
      throw UsageError("--resume: " + out.string() + " holds no " + kJournal +
                       " (nothing to resume); run without --resume");
    }
    planners::JournalContents contents = planners::ReadJournal(journal);
    if (!contents.header) {
      throw UsageError("--resume: " + journal.string() +
                       " has no readable header; start over with --force");
    }
    const std::string diff = planners::CompareHeaders(*contents.header, header);
    if (!diff.empty()) {
      throw UsageError("--resume: the journal in " + out.string() +
                       " was written by a different run:\n" + diff +
                       "use another --out, or --force to start over");
    }
    if (contents.dropped_bytes > 0) {
      std::fprintf(stderr, "note: dropped %llu bytes of a torn record left by an interrupted run\n",
                   static_cast<unsigned long long>(contents.dropped_bytes));
    }
    RemoveLeftovers(out);
    setup.journal.emplace(planners::JournalWriter::Reopen(journal, contents.valid_bytes));
    std::set<int> finished;
    for (const planners::ConditionOutcome& c : contents.conditions) finished.insert(c.condition);
    for (int c : header.conditions) {
      if (finished.count(c) == 0) setup.todo.push_back(c);
    }
    setup.already = header.conditions.size() - setup.todo.size();
  } else {
    PrepareOutputDirectory(out, options.force);
    RemovePreviousRun(out);
    setup.journal.emplace(planners::JournalWriter::Create(journal, header));
    setup.todo = header.conditions;
  }
  return setup;
}

// Regenerates every output from the journal alone, in condition order.
void WriteOutputs(const MonteCarloOptions& options, const fs::path& out,
                  const sim::Scenario& scenario, const planners::JournalHeader& header,
                  MonteCarloTiming timing, Clock::time_point run_start,
                  Clock::time_point output_start) {
  planners::JournalContents contents = planners::ReadJournal(out / kJournal);
  std::vector<planners::ConditionOutcome>& outcomes = contents.conditions;
  std::sort(outcomes.begin(), outcomes.end(),
            [](const auto& a, const auto& b) { return a.condition < b.condition; });
  std::vector<int> present;
  for (const planners::ConditionOutcome& c : outcomes) present.push_back(c.condition);
  if (present != header.conditions) {
    throw std::runtime_error("the journal does not hold every condition of the run");
  }
  const std::vector<planners::PlannerSummary> summaries =
      planners::Summarise(header.spec, header.num_steps, outcomes);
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
  const std::string report = sim::BuildOutput(out / "report.md", [&] {
    return ReportMarkdown(scenario, header, summaries, CanonicalCommand(options, header));
  });
  summary_json();
  const MonteCarloPlots plots =
      options.no_plots ? MonteCarloPlots{}
                       : BuildMonteCarloPlots(out, scenario, header, summaries, outcomes.front());
  sim::WriteFileAtomically(out / "pd_vs_time.csv", pd);
  sim::WriteFileAtomically(out / "per_condition.csv", per_condition);
  sim::WriteFileAtomically(out / "report.md", report);
  if (!options.no_plots) WriteMonteCarloPlots(out, plots);
  timing.output_seconds += SecondsSince(output_start);
  timing.wall_seconds = SecondsSince(run_start);
  // Last, so a complete summary.json means a complete run.
  sim::WriteFileAtomically(out / "summary.json", summary_json());

  const PhaseSeconds phases = SumPhases(outcomes);
  const double busy =
      timing.precompute_seconds + phases.plan + phases.fly + phases.metrics + timing.output_seconds;
  auto pct = [busy](double s) { return busy > 0.0 ? 100.0 * s / busy : 0.0; };
  std::fprintf(stderr,
               "montecarlo %s: %zu conditions x %zu planners x %d targets; %d evaluated now in "
               "%.2f s (%.2f conditions/s, %d rank(s) x %d thread(s))\n"
               "  time: precompute %.2f s (%.1f%%), plan %.2f s (%.1f%%), fly %.2f s (%.1f%%), "
               "metrics %.2f s (%.1f%%), output %.2f s (%.1f%%); phases summed over workers\n",
               scenario.name.c_str(), header.conditions.size(), header.spec.planners.size(),
               header.spec.num_targets, timing.evaluated, timing.wall_seconds,
               timing.wall_seconds > 0 ? timing.evaluated / timing.wall_seconds : 0.0, timing.ranks,
               timing.threads, timing.precompute_seconds, pct(timing.precompute_seconds),
               phases.plan, pct(phases.plan), phases.fly, pct(phases.fly), phases.metrics,
               pct(phases.metrics), timing.output_seconds, pct(timing.output_seconds));
  for (const planners::PlannerSummary& s : summaries) {
    std::printf("%-10s J %.5f ± %.5f   inside-FoV %.5f   detected by Tf %.4f ± %.4f\n",
                s.planner.c_str(), s.objective.mean, s.objective.sd, s.instant_average.mean,
                s.track_detection_final.mean, s.track_detection_final.sd);
  }
  std::printf("montecarlo -> %s\n", out.c_str());
}

// Refuses up front a run that would need more time or memory than the machine has.
void CheckMonteCarloSize(const sim::Scenario& scenario, const planners::JournalHeader& header,
                         int threads) {
  const double conditions = static_cast<double>(header.conditions.size());
  const double planners = static_cast<double>(header.spec.planners.size());
  const double targets = header.spec.num_targets;
  const double steps = scenario.NumSteps();
  const double workers = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  if (conditions * planners > kMaxPlans) {
    throw UsageError("--initial-conditions: " + sim::DescribeCount(conditions) + " conditions x " +
                     sim::DescribeCount(planners) +
                     " planners = " + sim::DescribeCount(conditions * planners) +
                     " plans, more than the limit of " + sim::DescribeCount(kMaxPlans) +
                     ": use fewer conditions (or --conditions to split the run)");
  }
  const double track_steps = conditions * planners * targets * (steps + 1);
  if (track_steps > kMaxTrackSteps) {
    throw UsageError("--targets: " + sim::DescribeCount(conditions) + " conditions x " +
                     sim::DescribeCount(planners) + " planners x " + sim::DescribeCount(targets) +
                     " targets x " + sim::DescribeCount(steps + 1) +
                     " steps = " + sim::DescribeCount(track_steps) +
                     " sampled track positions, more than the limit of " +
                     sim::DescribeCount(kMaxTrackSteps) +
                     ": use fewer --targets or --initial-conditions");
  }
  const double bytes = workers * (steps + 1) * targets * kTrackStepBytes +
                       conditions * planners * steps * kOutcomeStepBytes;
  if (bytes > sim::limits::kMemoryBytes) {
    throw UsageError("--targets: " + sim::DescribeCount(workers) + " workers x " +
                     sim::DescribeCount(targets) + " tracks x " + sim::DescribeCount(steps + 1) +
                     " steps, and the outcomes of " + sim::DescribeCount(conditions * planners) +
                     " plans, need about " + sim::DescribeBytes(bytes) +
                     ", more than the limit of " + sim::DescribeBytes(sim::limits::kMemoryBytes) +
                     ": use fewer --targets, --threads or --initial-conditions");
  }
  sim::CheckMarginalTable(scenario, scenario.NumSteps(), threads);
}

void RunMonteCarlo(const MonteCarloOptions& options) {
  const auto run_start = Clock::now();
  ScenarioOverrides overrides;
  overrides.seed = options.seed;
  const sim::Scenario scenario = LoadScenarioWithOverrides(options.file, overrides);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();

  planners::JournalHeader header;
  header.scenario_name = scenario.name;
  header.scenario_hash = planners::Fnv1a64(ReadBytes(options.file));
  header.spec.planners = ParsePlanners(options.planners, registry);
  header.spec.num_conditions = options.conditions;
  header.spec.num_targets = options.targets;
  header.spec.base_seed = scenario.seed;
  header.conditions = ParseConditions(options.subset, options.conditions);
  header.num_steps = scenario.NumSteps();
  for (const std::string& name : header.spec.planners) {  // bad parameters, sizes exit 2 up front
    registry.Validate(planners::ConditionScenario(scenario, name, scenario.seed));
  }
  CheckMonteCarloSize(scenario, header, options.threads);
  if (!options.no_plots) CheckGnuplotAvailable();
  const fs::path out = options.out.empty() ? fs::path("out") / (scenario.name + "_montecarlo")
                                           : fs::path(options.out);

  MpiTransport mpi;
  // Rank 0 prepares the directory; its verdict ("ok" + the conditions left, or the error and
  // its exit code) reaches every rank, so a refused run stops everywhere.
  std::optional<RootSetup> setup;
  std::string plan;
  if (mpi.root()) {
    try {
      setup.emplace(PrepareRoot(options, out, header));
      plan = "ok " + JoinInts(setup->todo);
    } catch (const UsageError& e) {
      plan = std::string("e2 ") + e.what();
      mpi.Broadcast(plan);
      throw;
    } catch (const std::exception& e) {
      plan = std::string("e1 ") + e.what();
      mpi.Broadcast(plan);
      throw;
    }
  }
  plan = mpi.Broadcast(plan);
  if (plan.rfind("e2", 0) == 0)
    throw UsageError("rank " + std::to_string(mpi.rank()) + ": rank 0 refused the run");
  if (plan.rfind("e1", 0) == 0) throw std::runtime_error("rank 0 failed to set up the run");
  std::vector<int> todo;
  if (plan.size() > 3) {
    for (const std::string& c : SplitCommas(plan.substr(3))) todo.push_back(std::stoi(c));
  }
  std::vector<int> mine;  // round-robin over ranks
  for (std::size_t j = 0; j < todo.size(); ++j) {
    if (static_cast<int>(j % static_cast<std::size_t>(mpi.size())) == mpi.rank()) {
      mine.push_back(todo[j]);
    }
  }

  MonteCarloTiming timing;
  timing.ranks = mpi.size();
  timing.evaluated = static_cast<int>(todo.size());
  timing.threads = options.threads > 0
                       ? options.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                         std::max(1, mpi.ranks_on_this_node()));
  planners::MonteCarloSpec spec = header.spec;
  const planners::PlanningContext context(scenario, timing.threads);
  try {
    if (!mine.empty()) {
      // Built once, before the workers start, so it is counted once and apart.
      const auto precompute_start = Clock::now();
      context.WorldStepCoverage();
      timing.precompute_seconds = SecondsSince(precompute_start);
    }
    ConditionPool pool(context, registry, spec, mine, timing.threads);
    if (!mpi.root()) {
      while (!pool.Exhausted()) {
        if (auto outcome = pool.Next(std::chrono::milliseconds(1000))) {
          mpi.SendRecord(planners::EncodeCondition(*outcome));
        }
      }
      mpi.SendDone();
      mpi.Finalize();
      return;
    }
    ProgressBar progress("montecarlo " + scenario.name);
    const long total = static_cast<long>(header.conditions.size());
    long done = static_cast<long>(setup->already);
    progress.Update(done, total);
    auto journal = [&](const std::string& payload) {
      const auto start = Clock::now();
      setup->journal->Append(planners::RecordKind::kCondition, payload);
      timing.output_seconds += SecondsSince(start);
      progress.Update(++done, total);
    };
    int ranks_done = 0;
    const auto wait = std::chrono::milliseconds(mpi.size() > 1 ? 5 : 1000);
    while (!pool.Exhausted() || ranks_done < mpi.size() - 1) {
      if (auto outcome = pool.Next(wait)) journal(planners::EncodeCondition(*outcome));
      while (auto message = mpi.Poll()) {
        if (message->done) {
          ++ranks_done;
        } else {
          planners::DecodeCondition(message->payload);  // a malformed record fails here, loudly
          journal(message->payload);
        }
      }
    }
  } catch (const std::exception& e) {
    if (mpi.size() > 1) {  // the other ranks would wait forever
      std::fprintf(stderr, "internal error (rank %d): %s\n", mpi.rank(), e.what());
      mpi.Abort(1);
    }
    throw;
  }
  mpi.Finalize();  // before gnuplot: no fork while MPI is live
  WriteOutputs(options, out, scenario, header, timing, run_start, Clock::now());
}

}  // namespace

void RunCommand(const MonteCarloOptions& options) {
  RunMonteCarlo(options);
}

}  // namespace trackcover::tools
