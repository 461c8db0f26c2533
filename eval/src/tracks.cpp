// Metrics 2 and 3: the flown positions against the M sampled tracks.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "trackcover/eval/montecarlo.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::eval {

sim::TargetTrack ConditionTrack(const sim::Scenario& scenario, std::uint64_t seed, int m) {
  std::mt19937_64 rng =
      sim::MakeStream(seed, sim::kStreamTargetTrack, static_cast<std::uint64_t>(m));
  return sim::SampleTrack(scenario.TargetModelOf(m), rng);
}

TrackPositions SampleTrackPositions(const sim::Scenario& scenario, std::uint64_t seed,
                                    int num_targets) {
  const int steps = scenario.NumSteps();
  TrackPositions positions(steps + 1, std::vector<Eigen::Vector2d>(num_targets));
  std::vector<Eigen::Vector2d> unit;
  for (int m = 0; m < num_targets; ++m) {
    const sim::TargetTrack track = ConditionTrack(scenario, seed, m);
    // TargetTrack::PositionAt's arithmetic at the world's times, with each segment's cos/sin
    // taken once instead of per step (they dominate otherwise): the same bits as sim::World,
    // which tests/montecarlo/test_shared_motion.cpp checks.
    const int segments = static_cast<int>(track.headings.size());
    unit.resize(segments);
    for (int j = 0; j < segments; ++j) {
      unit[j] = Eigen::Vector2d(std::cos(track.headings[j]), std::sin(track.headings[j]));
    }
    int j = 0;
    for (int k = 0; k <= steps; ++k) {
      const double t = scenario.TimeAt(k);
      while (j < segments - 1 && t > track.times[j + 1]) ++j;  // times only grow
      const double tau = std::clamp(t - track.times[j], 0.0, track.times[j + 1] - track.times[j]);
      positions[k][m] = track.waypoints[j] + track.speeds[j] * tau * unit[j];
    }
  }
  return positions;
}

TrackCounts CountTracks(const std::vector<std::vector<Eigen::Vector2d>>& sensors,
                        const std::vector<double>& radii, const TrackPositions& targets,
                        DetectionRecord* record) {
  if (sensors.size() != targets.size() || sensors.empty()) {
    throw std::invalid_argument("CountTracks: sensor and target rows differ");
  }
  const int steps = static_cast<int>(sensors.size()) - 1;
  const int n = static_cast<int>(radii.size());
  const int num_targets = static_cast<int>(targets[0].size());
  const double r_max = n > 0 ? *std::max_element(radii.begin(), radii.end()) : 0.0;
  // The x window only prunes; the decision is the world's exact test, so the window is widened
  // a little against rounding in the subtraction.
  const double window = r_max * (1.0 + 1e-12) + 1e-9;

  TrackCounts counts;
  counts.inside.assign(steps, 0);
  counts.detected.assign(steps, 0);
  counts.excess.assign(steps, 0);
  std::vector<char> seen(num_targets, 0);
  // The reports: given (the world's, under its sensor model), or P_d = 1's (the first step
  // inside some FoV), found below.
  const bool given = record != nullptr && !record->first_report.empty();
  if (given && static_cast<int>(record->first_report.size()) != num_targets) {
    throw std::invalid_argument("CountTracks: one first report per target is required");
  }
  std::vector<std::uint64_t> first =
      given ? record->first_report
            : std::vector<std::uint64_t>(record != nullptr ? num_targets : 0, 0);
  std::vector<std::uint64_t> kept(first.size(), 0);
  std::uint64_t detected = 0;
  std::vector<int> order(n);
  std::vector<double> sorted_x(n);
  for (int k = 1; k <= steps; ++k) {
    const std::vector<Eigen::Vector2d>& s = sensors[k];
    if (static_cast<int>(s.size()) != n) throw std::invalid_argument("CountTracks: sensor count");
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return s[a].x() < s[b].x(); });
    for (int a = 0; a < n; ++a) sorted_x[a] = s[order[a]].x();
    std::uint64_t inside = 0;
    std::uint64_t excess = 0;
    for (int m = 0; m < num_targets; ++m) {
      const Eigen::Vector2d& x = targets[k][m];
      int holding = 0;
      auto a =
          std::lower_bound(sorted_x.begin(), sorted_x.end(), x.x() - window) - sorted_x.begin();
      for (; a < n && sorted_x[a] <= x.x() + window; ++a) {
        const int i = order[a];
        if ((s[i] - x).squaredNorm() <= radii[i] * radii[i]) ++holding;
      }
      if (holding > 0) {
        ++inside;
        excess += static_cast<std::uint64_t>(holding - 1);
        if (!seen[m]) {
          seen[m] = 1;
          ++detected;
          if (record != nullptr && !given) first[m] = static_cast<std::uint64_t>(k);
        }
        if (record != nullptr && first[m] > 0 && static_cast<std::uint64_t>(k) > first[m]) {
          ++kept[m];
        }
      }
    }
    counts.inside[k - 1] = inside;
    counts.detected[k - 1] = detected;
    counts.excess[k - 1] = excess;
  }
  if (record != nullptr) {
    record->first_report = std::move(first);
    record->kept_steps = std::move(kept);
  }
  return counts;
}

}  // namespace trackcover::eval
