#include "trackcover/sim/scenario.hpp"

#include <cmath>
#include <utility>

#include "trackcover/sim/random.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::sim {
namespace {

// "FILE:LINE:COLUMN: KEY_PATH: MESSAGE", dropping the parts that are unknown, so the message
// reads like a compiler diagnostic and editors can jump to it.
std::string FormatScenarioError(const SourceLocation& where, const std::string& key_path,
                                const std::string& message) {
  // Appends only: GCC 12 at -O3 gives a false -Wrestrict on `":" + std::to_string(...)`.
  std::string out = where.file;
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    if (where.column > 0) out.append(":").append(std::to_string(where.column));
  }
  if (!out.empty()) out.append(": ");
  if (!key_path.empty()) out.append(key_path).append(": ");
  return out.append(message);
}

bool Overlaps(const Eigen::Vector2d& p, double radius, const std::vector<Eigen::Vector2d>& others,
              const std::vector<double>& other_radii) {
  for (std::size_t j = 0; j < others.size(); ++j) {
    if ((p - others[j]).norm() < radius + other_radii[j]) return true;
  }
  return false;
}

}  // namespace

ScenarioError::ScenarioError(SourceLocation where, std::string key_path, std::string message)
    : std::runtime_error(FormatScenarioError(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

SourceLocation Scenario::Where(const std::string& key) const {
  const auto it = locations.find(key);
  return it != locations.end() ? it->second : SourceLocation{source_file, 0, 0};
}

int Scenario::NumTargets() const {
  int n = 0;
  for (const TargetGroup& g : targets) n += g.count;
  return n;
}

int Scenario::GroupOfTarget(int m) const {
  const int total = NumTargets();
  if (total <= 0 || m < 0) throw std::out_of_range("Scenario: no target " + std::to_string(m));
  m %= total;
  for (std::size_t g = 0; g < targets.size(); ++g) {
    if (m < targets[g].count) return static_cast<int>(g);
    m -= targets[g].count;
  }
  return static_cast<int>(targets.size()) - 1;  // not reached: m < total
}

const TargetModel& Scenario::TargetModelOf(int m) const {
  return targets[GroupOfTarget(m)].model;
}

int Scenario::NumSteps() const {
  return static_cast<int>(std::lround((tf - t0) / time_step));
}

std::vector<Eigen::Vector2d> InitialPositions(const Scenario& scenario, std::uint64_t seed) {
  const auto n = scenario.sensors.size();
  std::vector<Eigen::Vector2d> positions(n, Eigen::Vector2d::Zero());
  // Drawn positions must clear every explicit one, including explicit ones later in the list,
  // so those are placed first.
  std::vector<Eigen::Vector2d> placed;
  std::vector<double> placed_radii;
  for (std::size_t i = 0; i < n; ++i) {
    const SensorSpec& sensor = scenario.sensors[i];
    if (sensor.initial_position) {
      positions[i] = *sensor.initial_position;
      placed.push_back(*sensor.initial_position);
      placed_radii.push_back(sensor.hull_radius);
    }
  }

  std::mt19937_64 rng = MakeStream(seed, kStreamInitialPositions);
  const Region& region = scenario.region;
  for (std::size_t i = 0; i < n; ++i) {
    const SensorSpec& sensor = scenario.sensors[i];
    if (sensor.initial_position) continue;
    const double h = sensor.hull_radius;
    const double width = region.Width() - 2.0 * h;
    const double height = region.Height() - 2.0 * h;
    bool done = false;
    for (int attempt = 0; attempt < limits::kMaxPlacementAttempts && width > 0.0 && height > 0.0;
         ++attempt) {
      // x before y in every attempt: the draw order is part of reproducibility.
      const double x = region.x_min + h + width * UniformOpen01(rng);
      const double y = region.y_min + h + height * UniformOpen01(rng);
      const Eigen::Vector2d p(x, y);
      if (!Overlaps(p, h, placed, placed_radii)) {
        positions[i] = p;
        placed.push_back(p);
        placed_radii.push_back(h);
        done = true;
        break;
      }
    }
    if (!done) {
      throw ScenarioError(scenario.Where("sensors"), "sensors",
                          "could not place vehicle " + std::to_string(i) + " of " +
                              std::to_string(n) + " without hull overlap after " +
                              std::to_string(limits::kMaxPlacementAttempts) + " attempts (seed " +
                              std::to_string(seed) +
                              "): the region is too crowded for that many hulls");
    }
  }
  return positions;
}

}  // namespace trackcover::sim
