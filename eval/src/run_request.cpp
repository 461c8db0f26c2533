// The request side of a Monte-Carlo run: the planner and condition lists, and the up-front
// refusal of a run that would need more time or memory than the limits allow.
#include <algorithm>
#include <set>
#include <thread>

#include "run_steps.hpp"
#include "trackcover/eval/run.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::eval {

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

std::vector<std::string> ParsePlannerList(const std::string& list,
                                          const planners::PlannerRegistry& registry,
                                          const std::string& option) {
  if (list == "all") return registry.Names();
  std::vector<std::string> names;
  std::string known;
  for (const std::string& name : registry.Names()) known += (known.empty() ? "" : ", ") + name;
  for (const std::string& name : SplitCommas(list)) {
    if (registry.Find(name) == nullptr) {
      throw sim::InputError(option + ": unknown planner '" + name + "'; registered: " + known +
                            " (or 'all')");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw sim::InputError(option + ": '" + name + "' is listed twice");
    }
    names.push_back(name);
  }
  return names;
}

std::vector<int> ParseConditionList(const std::string& text, int n, const std::string& option) {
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
      throw sim::InputError(option + ": '" + s + "' is not a condition index in 0.." +
                            std::to_string(n - 1));
    }
    return value;
  };
  for (const std::string& part : SplitCommas(text)) {
    const std::size_t dash = part.find('-');
    const int lo = parse(dash == std::string::npos ? part : part.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : parse(part.substr(dash + 1));
    if (hi < lo) throw sim::InputError(option + ": empty range '" + part + "'");
    for (int c = lo; c <= hi; ++c) chosen.insert(c);
  }
  return {chosen.begin(), chosen.end()};
}

void CheckMonteCarloSize(const sim::Scenario& scenario, const JournalHeader& header, int threads) {
  namespace limits = sim::limits;
  const double conditions = static_cast<double>(header.conditions.size());
  const double planners = static_cast<double>(header.spec.planners.size());
  const double targets = header.spec.Tracks();
  const double steps = scenario.NumSteps();
  const double workers = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  if (conditions * planners > limits::kMaxPlans) {
    throw sim::InputError(
        "--initial-conditions: " + sim::DescribeCount(conditions) + " conditions x " +
        sim::DescribeCount(planners) + " planners = " + sim::DescribeCount(conditions * planners) +
        " plans, more than the limit of " + sim::DescribeCount(limits::kMaxPlans) +
        ": use fewer conditions (or --conditions to split the run)");
  }
  const double track_steps = conditions * planners * targets * (steps + 1);
  if (track_steps > limits::kMaxTrackSteps) {
    throw sim::InputError("--targets: " + sim::DescribeCount(conditions) + " conditions x " +
                          sim::DescribeCount(planners) + " planners x " +
                          sim::DescribeCount(targets) + " targets x " +
                          sim::DescribeCount(steps + 1) +
                          " steps = " + sim::DescribeCount(track_steps) +
                          " sampled track positions, more than the limit of " +
                          sim::DescribeCount(limits::kMaxTrackSteps) +
                          ": use fewer --targets or --initial-conditions");
  }
  double closed = 0.0;
  for (const std::string& label : header.spec.planners) closed += ParseLabel(label).closed;
  const double missions = header.spec.num_targets;
  const double mission_steps = conditions * closed * missions * steps;
  if (mission_steps > limits::kMaxMissionSteps) {
    throw sim::InputError(
        "--targets: " + sim::DescribeCount(conditions) + " conditions x " +
        sim::DescribeCount(closed) + " closed-loop planners x " + sim::DescribeCount(missions) +
        " missions x " + sim::DescribeCount(steps) +
        " steps = " + sim::DescribeCount(mission_steps) + " world steps, more than the limit of " +
        sim::DescribeCount(limits::kMaxMissionSteps) +
        ": use fewer --targets or --initial-conditions");
  }
  const double bytes = workers * (steps + 1) * targets * limits::kTrackStepBytes +
                       conditions * planners * steps * limits::kOutcomeStepBytes +
                       conditions * planners * targets * limits::kOutcomeTargetBytes;
  if (bytes > limits::kMemoryBytes) {
    throw sim::InputError("--targets: " + sim::DescribeCount(workers) + " workers x " +
                          sim::DescribeCount(targets) + " tracks x " +
                          sim::DescribeCount(steps + 1) + " steps, and the outcomes of " +
                          sim::DescribeCount(conditions * planners) + " plans, need about " +
                          sim::DescribeBytes(bytes) + ", more than the limit of " +
                          sim::DescribeBytes(limits::kMemoryBytes) +
                          ": use fewer --targets, --threads or --initial-conditions");
  }
  // A closed-loop mission's world keeps a belief per target for the planners that read one.
  if (closed > 0) sim::CheckBeliefResources(scenario, scenario.NumTargets());
  sim::CheckMarginalTable(scenario, scenario.NumSteps(), threads);
}

}  // namespace trackcover::eval
