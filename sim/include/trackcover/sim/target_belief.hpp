#pragma once
// CONTRACT (issue 20) -- the interface the closed-loop planners code against. The helper that
// implements it may refine comments and add members, but must not change these signatures
// without telling the coordinator.
//
// The posterior over one target's state under its Markov motion model (eq. 4-5), learnt from
// every sensor's look: a particle filter whose particles carry position, the current
// interval's heading and speed, and a weight. Prediction moves each particle along its heading
// and redraws heading and speed from the interval's pdfs at each maneuvering time; the update
// multiplies weights by the likelihood of every sensor's Boolean report (detections and
// non-detections: negative information); systematic resampling when the effective sample size
// falls below resample_threshold * N. Deterministic from the generator it is given.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::sim {

struct BeliefSettings {
  int particles = 2000;             // N per target
  double resample_threshold = 0.5;  // resample when ESS < threshold * N
};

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

  // Moves every particle to time t >= Time() under the Markov model.
  void PredictTo(double t);
  // Bayes' rule for this step's looks at Time(). others_silent[i] (empty: all 1) is the
  // probability that no *other* target makes sensor i report (several targets: each belief is
  // updated with the others' predicted P_d, a product-of-marginals approximation; exact for
  // one target). Resamples when the ESS rule says so.
  void Update(std::span<const Look> looks, std::span<const double> others_silent = {});
  // sum of weights of particles inside the closed disk.
  double ProbabilityInDisk(const Eigen::Vector2d& center, double r) const;
};

// Updates every target's belief with one step's looks (computes each one's others_silent from
// the other beliefs). All beliefs must be at the same Time().
void UpdateBeliefs(std::span<TargetBelief> beliefs, std::span<const Look> looks);

// The predictive density of the targets' positions at each of `times` (all >= the beliefs'
// Time()), summed over the beliefs (so P_d from it is the expected number of targets in the
// disk), on `grid`, as a FastCoverage that CoverageField and the planners use like the prior's.
// Each particle's future maneuvers are drawn from a stream of `seed`; deterministic from it and
// independent of `threads`.
FastCoverage PredictiveCoverage(std::span<const TargetBelief> beliefs, const GridGeometry& grid,
                                std::vector<double> times, std::uint64_t seed, int threads = 1);

}  // namespace trackcover::sim
