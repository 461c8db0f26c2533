#pragma once
// The posterior over one target's state under its Markov motion model (eq. 4-5), learnt from
// every sensor's look: a particle filter whose particles carry position, the current
// interval's heading and speed, and a weight. Prediction moves each particle along its heading
// and redraws heading and speed from the interval's pdfs at each maneuvering time; the update
// multiplies weights by the likelihood of every sensor's Boolean report (detections and
// non-detections: negative information); systematic resampling when the effective sample size
// falls below resample_threshold * N. Deterministic from the generator it is given.
// docs/belief.md gives the likelihood, the resampling rule and the several-target
// approximation. (The issue-20 contract: the signatures below are what planners code against.)
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/belief_settings.hpp"  // BeliefSettings
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim {

struct Particle {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;  // the current interval's, rad
  double speed = 0.0;    // the current interval's, m/s
  double weight = 0.0;   // normalised: the weights of a belief sum to 1
};

// One sensor's report at the end of a step: where it looked, with what model, and whether it
// reported a detection (a true one or a false alarm: the report does not say which target).
struct Look {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double detection_probability = 1.0;  // P(report | a target inside the disk), eq. 3 when 1
  double false_alarm_rate = 0.0;       // expected false detections per step (Poisson)
  bool detected = false;
};

class TargetBelief {
 public:
  // N particles from the prior at model's T0 (x1 ~ N(mu, Sigma), interval 0's heading and
  // speed), drawn from `rng`, which the belief keeps for its resampling and predictions.
  TargetBelief(const TargetModel& model, const BeliefSettings& settings, std::mt19937_64 rng);

  double Time() const;
  const TargetModel& Model() const;
  std::span<const Particle> Particles() const;
  double EffectiveSampleSize() const;  // 1 / sum w^2
  int Resamplings() const;             // how many times it resampled so far
  const BeliefSettings& Settings() const;
  // Updates whose report had likelihood 0 at every particle (e.g. a detection, with no false
  // alarms, where no particle is): the belief keeps its weights then, and counts it here.
  int ImpossibleUpdates() const;
  Eigen::Vector2d MeanPosition() const;  // weighted

  // Moves every particle to time t >= Time() under the Markov model: a particle crossing a
  // maneuvering time t_j redraws heading and speed from interval j's pdfs (one Sample each,
  // particle by particle, from the belief's generator). Beyond Tf particles stand still, as
  // the world's targets do. Throws std::invalid_argument for t < Time() or a non-finite t.
  void PredictTo(double t);
  // Bayes' rule for this step's looks at Time(). others_silent[i] (empty: all 1) is the
  // probability that no *other* target makes sensor i report (several targets: each belief is
  // updated with the others' predicted P_d, a product-of-marginals approximation; exact for
  // one target). Resamples when the ESS rule says so. Throws std::invalid_argument when
  // others_silent is neither empty nor one entry per look.
  void Update(std::span<const Look> looks, std::span<const double> others_silent = {});
  // sum of weights of particles inside the closed disk.
  double ProbabilityInDisk(const Eigen::Vector2d& center, double r) const;

 private:
  void Resample();
  void Regularise();  // after resampling: headings and speeds parted (target_belief.cpp)
  void BinParticles(double cell);  // Update's index of the particles by position

  TargetModel model_;
  BeliefSettings settings_;
  std::mt19937_64 rng_;
  double time_ = 0.0;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;   // resampling's copy, kept to reuse its allocation
  std::vector<double> likelihood_;  // Update's posterior weights before normalising
  // (cos, sin) of every particle's heading: a heading holds for a whole interval, so
  // PredictTo's steps need not recompute them. Stale once a heading changes.
  std::vector<Eigen::Vector2d> directions_;
  bool directions_current_ = false;
  // Update's index: the particles of bin c are bin_particles_[bin_start_[c] .. bin_start_[c+1]).
  Eigen::Vector2d bin_origin_ = Eigen::Vector2d::Zero();
  double bin_cell_ = 0.0;
  int bins_x_ = 0, bins_y_ = 0;
  std::vector<int> bin_start_, bin_particles_, scratch_bin_fill_;
  int resamplings_ = 0;
  int impossible_updates_ = 0;
};

// Updates every target's belief with one step's looks (computes each one's others_silent from
// the other beliefs, all before any update). All beliefs must be at the same Time(): throws
// std::invalid_argument otherwise.
void UpdateBeliefs(std::span<TargetBelief> beliefs, std::span<const Look> looks);

// The predictive density of the targets' positions at each of `times` (all >= the beliefs'
// Time()), summed over the beliefs (so P_d from it is the expected number of targets in the
// disk), on `grid`, as a FastCoverage that CoverageField and the planners use like the prior's.
// Each particle's future maneuvers are drawn from MakeStream(seed, kStreamBeliefPredictive, b)
// for belief b, particle by particle, before the per-time work is spread over `threads`
// workers (0: all cores): deterministic from the seed and independent of `threads`. Each
// particle is deposited with the cubic B-spline weights of its 4 x 4 nearest nodes, so the
// density and P_d are smooth in s (the deposit blurs by h^2/3 per axis). Particles off the grid
// are dropped, as the prior's mass is. Throws std::invalid_argument for a time before the
// beliefs' Time() or after Tf, or beliefs at different times.
FastCoverage PredictiveCoverage(std::span<const TargetBelief> beliefs, const GridGeometry& grid,
                                std::vector<double> times, std::uint64_t seed, int threads = 1);

// The same predictive (the same particles, flights and draws) with the mass each particle
// deposits at times[k] reduced by the looks planned before it: its weight is multiplied by
// (1 - detection_probability) for every look of planned_looks[l], l < k, whose closed disk holds
// the particle at times[l] (looks' `detected` and false alarms play no part). With a plan's own
// looks, P_d from it at times[k] is the expected number of targets that its looks at times[k]
// see first; summed over a plan of disjoint disks, the expected number seen at least once (one
// target: the probability that it is seen by the last time). `times` must increase; throws
// std::invalid_argument when planned_looks does not hold one list per time.
FastCoverage PredictiveCoverage(std::span<const TargetBelief> beliefs, const GridGeometry& grid,
                                std::vector<double> times, std::uint64_t seed, int threads,
                                std::span<const std::vector<Look>> planned_looks);

}  // namespace trackcover::sim
