#include "sites/random_planner.hpp"

#include <algorithm>

#include "sites/site_planner.hpp"
#include "trackcover/sim/random.hpp"

namespace trackcover::planners {

std::vector<Eigen::Vector2d> RandomSites(const sim::Region& region, int n, std::uint64_t seed,
                                         double min_distance) {
  std::mt19937_64 rng = sim::MakeStream(seed, sim::kStreamPlanner);
  std::vector<Eigen::Vector2d> sites;
  sites.reserve(n);
  constexpr int kTries = 1000;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d candidate;
    for (int attempt = 0; attempt < kTries; ++attempt) {
      candidate = {region.x_min + sim::UniformOpen01(rng) * region.Width(),
                   region.y_min + sim::UniformOpen01(rng) * region.Height()};
      const bool clear = std::all_of(sites.begin(), sites.end(), [&](const Eigen::Vector2d& s) {
        return (s - candidate).norm() >= min_distance;
      });
      if (clear) break;
    }
    sites.push_back(candidate);
  }
  return sites;
}

PlannerEntry RandomPlannerEntry() {
  PlannerEntry entry;
  entry.name = "random";
  entry.summary = "fixed sites sampled uniformly in the region, reached under the dynamics";
  entry.params = {
      ControlWeightParam(),
      {"separation",
       ParamType::kChoice,
       "fov",
       std::nullopt,
       std::nullopt,
       {"fov", "none"},
       "fov: sites keep the FoV-separation constraint ||s_i - s_l|| >= r_i + r_l; none: pure "
       "uniform"}};
  entry.make = [](const PlanningContext& context, const ParamValues& values) {
    const sim::Scenario& scenario = context.scenario();
    double max_fov = 0.0;
    for (const sim::SensorSpec& s : scenario.sensors) max_fov = std::max(max_fov, s.fov_radius);
    const double min_distance = values.Choice("separation") == "fov" ? 2.0 * max_fov : 0.0;
    return std::make_unique<SitePlanner>(
        "random",
        [min_distance](const sim::Scenario& sc, const std::vector<Eigen::Vector2d>&) {
          return RandomSites(sc.region, sc.NumSensors(), sc.seed, min_distance);
        },
        values.Double("control_weight"));
  };
  return entry;
}

}  // namespace trackcover::planners
