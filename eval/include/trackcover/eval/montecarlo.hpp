#pragma once
// Section V's Monte-Carlo evaluation: N random initial conditions x every chosen planner. In the
// open loop each (condition, planner) is flown once with no target (FlyPlan): a planner in the
// open loop ignores detections, so the vehicles' motion does not depend on the target, and the
// same flown positions are then measured against the condition's M sampled tracks
// (docs/montecarlo.md gives the proof that this equals flying the world with the targets in
// it). In the closed loop the planner reacts to the sensors' reports, so each (condition, track)
// is flown as its own mission with that track in the world (docs/closed-loop-montecarlo.md).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trackcover/planners/context.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::eval {

// --loop: which loops every planner is evaluated in.
enum class LoopMode { kOpen, kClosed, kBoth };

// Whether the sensors' reports are random (some sensor has P_d < 1 or false alarms): the open
// loop then takes them from the world, one mission per target set, like the closed loop.
bool RandomReports(const sim::Scenario& scenario);

// A planner of the run is a label: NAME (the registry's planner NAME in the open loop) or
// NAME:closed (the same planner in the closed loop, one mission per track).
inline constexpr std::string_view kClosedSuffix = ":closed";
struct PlannerLabel {
  std::string planner;  // the registry name
  bool closed = false;
};
PlannerLabel ParseLabel(const std::string& label);
// The labels of `planners` under `mode`, in output order; with both, NAME then NAME:closed.
std::vector<std::string> LoopLabels(const std::vector<std::string>& planners, LoopMode mode);
// The mode whose LoopLabels `labels` are: open with no closed label, closed with only closed ones.
LoopMode LoopOf(const std::vector<std::string>& labels);
// "open", "closed" or "both"; anything else throws sim::InputError naming `option`.
LoopMode ParseLoopMode(const std::string& text, const std::string& option = "--loop");
std::string LoopModeName(LoopMode mode);

struct MonteCarloSpec {
  std::vector<std::string> planners;  // labels (ParseLabel), in output order
  int num_conditions = 100;           // N
  int num_targets = 1000;             // M sampled target sets (missions) per condition
  int targets_per_mission = 1;        // T: the scenario's targets, each set holds one of each
  std::uint64_t base_seed = 1;
  // Tracks per condition: M x T; track m T + j is target j of set m (Scenario::TargetModelOf).
  int Tracks() const { return num_targets * targets_per_mission; }
};

// Condition c uses seed base_seed + c (mod 2^64) for its starts, its M tracks and the planners'
// randomness, so `trackcover run FILE --planner P --seed <base + c>` replays it alone.
std::uint64_t ConditionSeed(std::uint64_t base_seed, int condition);

// The base scenario with `seed` and `planner`: the file's planner parameters are kept when the
// file names the same planner, otherwise the planner's defaults apply.
sim::Scenario ConditionScenario(const sim::Scenario& base, const std::string& planner,
                                std::uint64_t seed);

// The scenario `label` flies in condition `seed`: ConditionScenario for its planner and, when
// the planner declares a `loop` parameter, `loop` set to the label's loop (the file's other
// parameters kept, so the planner's own closed-loop defaults apply to what it does not set).
sim::Scenario LabelScenario(const sim::Scenario& base, const planners::PlannerRegistry& registry,
                            const std::string& label, std::uint64_t seed);

// Track m of a condition: SampleTrack from MakeStream(seed, kStreamTargetTrack, m), as
// sim::RunMission draws it.
sim::TargetTrack ConditionTrack(const sim::Scenario& scenario, std::uint64_t seed, int m);

// positions[k][m] at t_0 .. t_K of tracks m = 0 .. M-1 (ConditionTrack), at the world's times.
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

// What the sensors reported of each sampled target (open loop: the M tracks against the one
// flight; closed loop: each mission's target), the issue-20 figures: a target is detected when
// a sensor reports it, which under P_d = 1 is when it is first inside some FoV.
struct DetectionRecord {
  std::vector<std::uint64_t> first_report;  // per target: the first step 1..K reporting it; 0 never
  std::vector<std::uint64_t> kept_steps;    // per target: steps after that with it inside some FoV
  std::uint64_t flights = 0;                // missions flown: 1 open, M closed
  std::uint64_t false_detections = 0;       // reports of no target, summed over the flights
};

// sensors[k][i] for k = 0 .. K (row 0, the starts, is not a detection step), targets[k][m].
// `record`, when given, gets kept_steps of targets 0 .. M-1 after the first reports it holds (the
// world's), or, when it holds none, first_report as P_d = 1 reports them (the first step inside
// some FoV) and kept_steps after that.
TrackCounts CountTracks(const std::vector<std::vector<Eigen::Vector2d>>& sensors,
                        const std::vector<double>& radii, const TrackPositions& targets,
                        DetectionRecord* record = nullptr);

struct PlannerOutcome {
  std::string planner;  // the label
  // Closed loop: pd_sum, objective and counts are over the M missions (means of pd_sum and J,
  // sums of the counts), the separation violation their worst and the contacts their sum.
  std::vector<double> pd_sum;  // metric 1: sum_i P_d(i, t_k) of the flown trajectories, k = 1..K
  TrackCounts counts;          // metrics 2 and 3 (and the overlap) against the M tracks
  double objective = 0.0;      // J, the time average of pd_sum
  double max_separation_violation = 0.0;  // m^2; 0 means the FoVs never overlapped
  int contact_events = 0;
  DetectionRecord detections;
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

// DetectionRecord's figures over the targets of some conditions (pooled: every target weighs
// the same).
struct ReportSummary {
  Band reported;        // per step: the fraction of targets reported by t_k, over conditions
  Stat detected_by_tf;  // fraction of targets reported by Tf, over conditions
  // The step t_k by which half the targets were reported (t_k - T0 is the median time to the
  // first detection, undetected targets counting as never); none when fewer than half ever were.
  std::optional<int> first_report_median_step;
  // Mean over reported targets with a step after the first report of the fraction of those
  // steps with the target inside some FoV; none when no target qualifies.
  std::optional<double> track_keeping_mean;
  double false_detections_mean = 0.0;  // per flight
};
// `records` in condition order, one per condition.
ReportSummary SummariseReports(const std::vector<const DetectionRecord*>& records, int num_steps);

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
  ReportSummary reports;  // the sensors' reports of the targets
  // ... per target group of a scenario with several (`targets:` entries; AddGroupReports).
  std::vector<ReportSummary> by_group;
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
