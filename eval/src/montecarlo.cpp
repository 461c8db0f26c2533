#include "trackcover/eval/montecarlo.hpp"

#include <chrono>
#include <stdexcept>

#include "trackcover/eval/closed_loop.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::eval {
namespace {

bool Declares(const planners::PlannerEntry& entry, const std::string& key) {
  for (const planners::ParamDecl& decl : entry.params) {
    if (decl.name == key) return true;
  }
  return false;
}

// Sets `key` to `value`, whatever the file says.
void SetParam(sim::PlannerSpec& planner, const std::string& key, const std::string& value) {
  for (sim::PlannerParam& param : planner.params) {
    if (param.key == key) {
      param.value = value;
      return;
    }
  }
  planner.params.push_back({key, value, sim::SourceLocation{"montecarlo --loop", 0, 0}});
}

}  // namespace

bool RandomReports(const sim::Scenario& scenario) {
  for (const sim::SensorSpec& sensor : scenario.sensors) {
    if (sensor.detection_probability < 1.0 || sensor.false_alarm_rate > 0.0) return true;
  }
  return false;
}

PlannerLabel ParseLabel(const std::string& label) {
  const std::size_t n = kClosedSuffix.size();
  if (label.size() > n && label.compare(label.size() - n, n, kClosedSuffix) == 0) {
    return {label.substr(0, label.size() - n), true};
  }
  return {label, false};
}

std::vector<std::string> LoopLabels(const std::vector<std::string>& planners, LoopMode mode) {
  std::vector<std::string> labels;
  for (const std::string& name : planners) {
    if (mode != LoopMode::kClosed) labels.push_back(name);
    if (mode != LoopMode::kOpen) labels.push_back(name + std::string(kClosedSuffix));
  }
  return labels;
}

std::uint64_t ConditionSeed(std::uint64_t base_seed, int condition) {
  if (condition < 0) throw std::invalid_argument("negative condition index");
  return base_seed + static_cast<std::uint64_t>(condition);  // wraps mod 2^64 by definition
}

LoopMode LoopOf(const std::vector<std::string>& labels) {
  std::size_t closed = 0;
  for (const std::string& label : labels) closed += ParseLabel(label).closed ? 1 : 0;
  if (closed == 0) return LoopMode::kOpen;
  return closed == labels.size() ? LoopMode::kClosed : LoopMode::kBoth;
}

LoopMode ParseLoopMode(const std::string& text, const std::string& option) {
  if (text == "open") return LoopMode::kOpen;
  if (text == "closed") return LoopMode::kClosed;
  if (text == "both") return LoopMode::kBoth;
  throw sim::InputError(option + ": expected open, closed or both, got '" + sim::OneLine(text) +
                        "'");
}

std::string LoopModeName(LoopMode mode) {
  switch (mode) {
    case LoopMode::kOpen:
      return "open";
    case LoopMode::kClosed:
      return "closed";
    case LoopMode::kBoth:
      return "both";
  }
  return "open";
}

sim::Scenario ConditionScenario(const sim::Scenario& base, const std::string& planner,
                                std::uint64_t seed) {
  sim::Scenario scenario = base;
  scenario.seed = seed;
  if (scenario.planner.name != planner) {
    scenario.planner.name = planner;
    scenario.planner.params.clear();
    scenario.planner.where = sim::SourceLocation{"montecarlo --planners", 0, 0};
  }
  return scenario;
}

sim::Scenario LabelScenario(const sim::Scenario& base, const planners::PlannerRegistry& registry,
                            const std::string& label, std::uint64_t seed) {
  const PlannerLabel parsed = ParseLabel(label);
  sim::Scenario scenario = ConditionScenario(base, parsed.planner, seed);
  const planners::PlannerEntry* entry = registry.Find(parsed.planner);
  if (entry == nullptr) throw std::invalid_argument("unknown planner '" + parsed.planner + "'");
  // A planner without a loop parameter never reacts: its closed label flies it per track as is.
  // One with it runs the label's loop with the file's other parameters, so its closed-loop
  // defaults (the re-planning period) apply unless the file sets them.
  if (Declares(*entry, "loop"))
    SetParam(scenario.planner, "loop", parsed.closed ? "closed" : "open");
  return scenario;
}

ConditionOutcome EvaluateCondition(const planners::PlanningContext& context,
                                   const planners::PlannerRegistry& registry,
                                   const MonteCarloSpec& spec, int condition) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  const sim::Scenario& base = context.scenario();
  ConditionOutcome outcome;
  outcome.condition = condition;
  outcome.seed = ConditionSeed(spec.base_seed, condition);

  const auto tracks_start = Clock::now();
  const TrackPositions targets = SampleTrackPositions(base, outcome.seed, spec.Tracks());
  outcome.track_seconds = seconds_since(tracks_start);

  std::vector<double> radii;
  for (const sim::SensorSpec& sensor : base.sensors) radii.push_back(sensor.fov_radius);
  for (const std::string& label : spec.planners) {
    const sim::Scenario scenario = LabelScenario(base, registry, label, outcome.seed);
    const planners::PlannerEntry& entry = *registry.Find(scenario.planner.name);
    if (ParseLabel(label).closed) {
      outcome.planners.push_back(FlyClosedLoop(context, entry, scenario, spec.num_targets));
      outcome.planners.back().planner = label;
      continue;
    }
    // A fresh planner per condition: no state leaks from one condition into the next.
    const auto make_start = Clock::now();
    std::unique_ptr<sim::Planner> planner = entry.make(
        context, planners::ValidateParams(entry.name, entry.params, scenario.planner.params));
    const double make_seconds = seconds_since(make_start);
    const planners::FlownPlan flown = planners::FlyPlan(context, *planner, scenario);

    PlannerOutcome result;
    result.planner = label;
    result.pd_sum = flown.pd_sum;
    result.objective = flown.objective;
    result.max_separation_violation = flown.max_separation_violation;
    result.contact_events = flown.contact_events;
    result.plan_seconds = make_seconds + flown.plan_seconds;
    result.fly_seconds = flown.fly_seconds;
    const auto metric_start = Clock::now();
    result.counts = CountTracks(flown.positions, radii, targets, &result.detections);
    result.detections.flights = 1;
    if (RandomReports(scenario)) {
      // The flight is the same, but what the sensors report of it is drawn by the world: each
      // target set flies as a mission (as the closed loop's) for the world's reports of it.
      result.detections = FlyClosedLoop(context, entry, scenario, spec.num_targets).detections;
    }
    result.metric_seconds = seconds_since(metric_start);
    outcome.planners.push_back(std::move(result));
  }
  return outcome;
}

}  // namespace trackcover::eval
