#pragma once
// Section V's Monte-Carlo evaluation: N random initial conditions x every chosen planner. Each
// (condition, planner) is flown once with no target (FlyPlan): every shipped planner ignores
// detections, so the vehicles' motion does not depend on the target, and the same flown
// positions are then measured against the condition's M sampled tracks. docs/montecarlo.md
// gives the design and the proof that this equals flying the world with the targets in it.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::eval {

struct MonteCarloSpec {
  std::vector<std::string> planners;  // registry names, in output order
  int num_conditions = 100;           // N
  int num_targets = 1000;             // M sampled tracks per condition
  std::uint64_t base_seed = 1;
};

// Condition c uses seed base_seed + c (mod 2^64) for its starts, its M tracks and the planners'
// randomness, so `trackcover run FILE --planner P --seed <base + c>` replays it alone.
std::uint64_t ConditionSeed(std::uint64_t base_seed, int condition);

// The base scenario with `seed` and `planner`: the file's planner parameters are kept when the
// file names the same planner, otherwise the planner's defaults apply.
sim::Scenario ConditionScenario(const sim::Scenario& base, const std::string& planner,
                                std::uint64_t seed);

// positions[k][m] at t_0 .. t_K of tracks m = 0 .. M-1, drawn exactly as sim::RunMission draws
// them: track m from MakeStream(seed, kStreamTargetTrack, m).
using TrackPositions = std::vector<std::vector<Eigen::Vector2d>>;
TrackPositions SampleTrackPositions(const sim::Scenario& scenario, std::uint64_t seed,
                                    int num_targets);

// Integer counts over the M tracks per step k = 1 .. K (index k - 1), with the world's
// detection test ||s_i - x||^2 <= r_i^2 (sim::World, eq. 3).
struct TrackCounts {
  std::vector<std::uint64_t> inside;    // tracks inside some FoV at t_k: metric 2's numerator
  std::vector<std::uint64_t> detected;  // tracks inside some FoV at some t_1 .. t_k: metric 3's
  // sum over tracks of (FoVs holding it - 1) where positive: what eq. 15 counts twice.
  std::vector<std::uint64_t> excess;
};

// sensors[k][i] for k = 0 .. K (row 0, the starts, is not a detection step), targets[k][m].
TrackCounts CountTracks(const std::vector<std::vector<Eigen::Vector2d>>& sensors,
                        const std::vector<double>& radii, const TrackPositions& targets);

struct PlannerOutcome {
  std::string planner;
  std::vector<double> pd_sum;  // metric 1: sum_i P_d(i, t_k) of the flown trajectories, k = 1..K
  TrackCounts counts;          // metrics 2 and 3 (and the overlap) against the M tracks
  double objective = 0.0;      // J, the time average of pd_sum
  double max_separation_violation = 0.0;  // m^2; 0 means the FoVs never overlapped
  int contact_events = 0;
  // Wall time on one worker; not part of any byte-identical output.
  double plan_seconds = 0.0;
  double fly_seconds = 0.0;
  double metric_seconds = 0.0;
};

struct ConditionOutcome {
  int condition = 0;
  std::uint64_t seed = 0;
  double track_seconds = 0.0;            // sampling the M tracks (shared by the planners)
  std::vector<PlannerOutcome> planners;  // in spec order
};

// Plans, flies and measures every planner of `spec` from condition `condition`. Shares only
// the const context and registry, so workers may call it concurrently; the result depends on
// nothing but the arguments.
ConditionOutcome EvaluateCondition(const planners::PlanningContext& context,
                                   const planners::PlannerRegistry& registry,
                                   const MonteCarloSpec& spec, int condition);

// Mean and sample SD (N - 1 in the denominator; 0 for one condition) over conditions.
struct Stat {
  double mean = 0.0;
  double sd = 0.0;
};

struct Band {  // per step k = 1 .. K
  std::vector<double> mean;
  std::vector<double> sd;
};

struct PlannerSummary {
  std::string planner;
  Band analytic;               // metric 1
  Band instant;                // metric 2: inside / M
  Band track_detection;        // metric 3: detected / M
  Band overcount;              // excess / M: how far eq. 15 exceeds the union through overlap
  Stat objective;              // J (time average of metric 1)
  Stat instant_average;        // time average of metric 2
  Stat track_detection_final;  // metric 3 at Tf
  Stat overcount_average;
  int overlap_conditions = 0;  // conditions whose flown FoVs overlapped at some step
  double max_separation_violation = 0.0;
  double plan_seconds_mean = 0.0;
  double fly_seconds_mean = 0.0;
  double metric_seconds_mean = 0.0;
};

// `outcomes` in condition order (the order fixes every floating-point sum); one summary per
// planner of `spec`.
std::vector<PlannerSummary> Summarise(const MonteCarloSpec& spec, int num_steps,
                                      const std::vector<ConditionOutcome>& outcomes);

}  // namespace trackcover::eval
