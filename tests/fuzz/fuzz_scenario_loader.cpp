// Fuzz target for the strict scenario loader: any bytes, read as YAML text, give a Scenario
// that keeps the loader's promises or a ScenarioError with a message; anything else (a crash,
// a sanitizer report, another exception type escaping) is a bug. libFuzzer calls it in the
// clang fuzz build; replay_main.cpp calls it on the committed corpus in every build.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "trackcover/sim/scenario_loader.hpp"

namespace {

// What every loaded scenario guarantees downstream (scenario_loader.cpp checks each at load).
bool KeepsPromises(const trackcover::sim::Scenario& s) {
  if (s.name.empty() || s.sensors.empty() || s.planner.name.empty()) return false;
  if (!(s.tf > s.t0) || !(s.time_step > 0.0) || s.NumSteps() < 1) return false;
  if (!(s.region.x_max > s.region.x_min) || !(s.region.y_max > s.region.y_min)) return false;
  const auto& intervals = s.targets[0].model.intervals;
  if (intervals.empty() || intervals.front().start != s.t0 || intervals.back().end != s.tf) {
    return false;
  }
  for (std::size_t j = 1; j < intervals.size(); ++j) {
    if (intervals[j].start != intervals[j - 1].end) return false;  // an exact cover
  }
  for (const auto& sensor : s.sensors) {
    if (sensor.initial_position && !s.region.Contains(*sensor.initial_position)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const trackcover::sim::Scenario scenario = trackcover::sim::LoadScenarioText(text, "fuzz.yaml");
    if (!KeepsPromises(scenario)) std::abort();
  } catch (const trackcover::sim::ScenarioError& e) {
    if (e.message().empty()) std::abort();  // every rejection says what was expected
  }
  return 0;
}
