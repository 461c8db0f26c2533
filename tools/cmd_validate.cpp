// `trackcover validate FILE`: load and check a scenario (planner and parameters included) and
// print a one-screen summary.
#include <cstdio>
#include <numbers>

#include "cli_common.hpp"
#include "commands.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/planners/registry.hpp"

namespace trackcover::tools {
namespace {

std::string Pdf(const sim::ScalarDistribution& d, double scale, const char* unit) {
  char text[160];
  if (d.kind == sim::DistributionKind::kUniform) {
    std::snprintf(text, sizeof text, "U(%.4g, %.4g) %s", d.low * scale, d.high * scale, unit);
  } else {
    std::snprintf(text, sizeof text, "TN(mean %.4g, sd %.4g; [%.4g, %.4g]) %s", d.mean * scale,
                  d.sd * scale, d.low * scale, d.high * scale, unit);
  }
  return text;
}

void PrintSummary(const sim::Scenario& s, const planners::PlannerEntry& planner,
                  const planners::ParamValues& params) {
  std::printf("scenario   %s  (%s)\n", s.name.c_str(), s.source_file.c_str());
  if (!s.description.empty()) std::printf("             %s\n", s.description.c_str());
  std::printf("region     x [%g, %g] m, y [%g, %g] m\n", s.region.x_min, s.region.x_max,
              s.region.y_min, s.region.y_max);
  std::printf("horizon    (%g, %g] s, time step %g s, %d steps, seed %llu\n", s.t0, s.tf,
              s.time_step, s.NumSteps(), static_cast<unsigned long long>(s.seed));
  const double deg = 180.0 / std::numbers::pi;
  for (std::size_t g = 0; g < s.targets.size(); ++g) {
    const sim::TargetModel& target = s.targets[g].model;
    const auto& mu = target.initial_mean;
    const auto& cov = target.initial_covariance;
    // One target keeps the one-line heading it always had.
    const std::string label =
        s.targets.size() == 1 && s.targets[g].count == 1
            ? "target    "
            : "target " + std::to_string(g) + " (count " + std::to_string(s.targets[g].count) + ")";
    std::printf("%s x1 ~ N([%g, %g], [[%g, %g], [%g, %g]]), %zu intervals\n", label.c_str(), mu.x(),
                mu.y(), cov(0, 0), cov(0, 1), cov(1, 0), cov(1, 1), target.intervals.size());
    for (std::size_t j = 0; j < target.intervals.size(); ++j) {
      const sim::ManeuverInterval& in = target.intervals[j];
      std::printf("  j=%-3zu (%g, %g] s  heading %-34s speed %s\n", j + 1, in.start, in.end,
                  Pdf(in.heading, deg, "deg").c_str(), Pdf(in.speed, 1.0, "m/s").c_str());
    }
  }
  int explicit_starts = 0;
  for (const sim::SensorSpec& sensor : s.sensors)
    explicit_starts += sensor.initial_position ? 1 : 0;
  std::printf("sensors    n = %d (%d explicit starts, %d drawn uniformly from the seed)\n",
              s.NumSensors(), explicit_starts, s.NumSensors() - explicit_starts);
  for (std::size_t i = 0; i < s.sensors.size(); ++i) {
    const sim::SensorSpec& sensor = s.sensors[i];
    // Consecutive identical sensors are shown once as a range.
    std::size_t last = i;
    while (last + 1 < s.sensors.size() && s.sensors[last + 1].fov_radius == sensor.fov_radius &&
           s.sensors[last + 1].hull_radius == sensor.hull_radius &&
           s.sensors[last + 1].dynamics.kind == sensor.dynamics.kind &&
           s.sensors[last + 1].dynamics.a == sensor.dynamics.a &&
           s.sensors[last + 1].dynamics.b == sensor.dynamics.b &&
           s.sensors[last + 1].detection_probability == sensor.detection_probability &&
           s.sensors[last + 1].false_alarm_rate == sensor.false_alarm_rate) {
      ++last;
    }
    // The paper's Boolean model (pd 1, no false alarm) is not repeated on every line.
    char model[96] = "";
    if (sensor.detection_probability != 1.0 || sensor.false_alarm_rate != 0.0) {
      std::snprintf(model, sizeof model, ", pd %g, %g false alarms/step",
                    sensor.detection_probability, sensor.false_alarm_rate);
    }
    std::printf("  %zu..%zu  fov r = %g m%s, hull %g m, %s (state dim %d)\n", i, last,
                sensor.fov_radius, model, sensor.hull_radius,
                sim::ToString(sensor.dynamics.kind).c_str(), sensor.dynamics.StateDim());
    i = last;
  }
  if (s.locations.count("belief") > 0) {
    std::printf("belief     %d particles per target, resample when ESS < %g N\n",
                s.belief.particles, s.belief.resample_threshold);
  }
  std::printf("planner    %s: %s\n", planner.name.c_str(), planner.summary.c_str());
  for (const auto& [key, value] : params.All())
    std::printf("  %s = %s\n", key.c_str(), value.c_str());
  std::printf("ok\n");
}

}  // namespace

void RunCommand(const ValidateOptions& options) {
  const sim::Scenario scenario = LoadScenarioWithOverrides(options.file, options.overrides);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  // Every check `plan` makes before any work, and so every one `run`, `figure` and `montecarlo`
  // make (they need no more than plan does): one function, so they cannot drift apart.
  const planners::ParamValues params = planners::CheckBeforeWork(registry, scenario);
  PrintSummary(scenario, *registry.Find(scenario.planner.name), params);
}

}  // namespace trackcover::tools
