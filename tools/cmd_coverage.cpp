// `trackcover coverage FILE --time T --at X,Y --radius R [--exact|--fast]`: P_d of one sensor
// at (X, Y) at time T for the file's target model, and its gradient, as one JSON line.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

#include "cli_common.hpp"
#include "commands.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::tools {
namespace {

double ParseNumber(const std::string& text, const std::string& what) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(value)) {
    throw UsageError(what + " expects a finite number, got '" + text + "'");
  }
  return value;
}

Eigen::Vector2d ParsePoint(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw UsageError("--at expects X,Y, got '" + text + "'");
  return {ParseNumber(text.substr(0, comma), "--at X"),
          ParseNumber(text.substr(comma + 1), "--at Y")};
}

// Shortest text that reads back as the same double ("-0" kept, unlike sim::FormatNumber, so the
// output stays as it was); a NaN or infinity throws OutputError naming `key`.
std::string Json(double x, const char* key = "") {
  if (!std::isfinite(x)) sim::FormatNumber(x, std::string("stdout: key '") + key + "'");
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace

void RunCommand(const CoverageOptions& options) {
  const double t = ParseNumber(options.time, "--time");
  const Eigen::Vector2d s = ParsePoint(options.at);
  const double r = ParseNumber(options.radius, "--radius");
  if (!(r > 0.0)) throw UsageError("--radius must be positive, got " + options.radius);
  const sim::Scenario scenario = sim::LoadScenarioFile(options.file);
  // Every group covers (T0, Tf] (checked at load).
  const double t0 = scenario.t0;
  const double tf = scenario.tf;
  if (!(t >= t0 && t <= tf)) {
    throw UsageError("--time " + options.time + " is outside the target model's [" + Json(t0) +
                     ", " + Json(tf) + "] s");
  }
  // Several targets: the expected number of targets in the disk, sum over groups of count x P_d.
  Eigen::Vector2d grad = Eigen::Vector2d::Zero();
  double p = 0.0;
  for (int g = 0; g < static_cast<int>(scenario.targets.size()); ++g) {
    const sim::CoverageModel model = sim::CoverageModel::Build(scenario, g);
    Eigen::Vector2d group_grad = Eigen::Vector2d::Zero();
    double group_p = 0.0;
    if (options.fast) {
      const sim::FastCoverage fast(model, {t});
      group_p = fast.Pd(0, s, r, &group_grad);
    } else {
      group_p = model.ExactPd(t, s, r, &group_grad);
    }
    const double count = scenario.targets[g].count;
    p += count * group_p;
    grad += count * group_grad;
  }
  std::printf("{\"p\": %s, \"grad\": [%s, %s]}\n", Json(p, "p").c_str(),
              Json(grad.x(), "grad").c_str(), Json(grad.y(), "grad").c_str());
}

}  // namespace trackcover::tools
