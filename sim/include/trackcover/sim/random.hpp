#pragma once
// Portable random variates. std::*_distribution output differs between standard libraries,
// so every draw goes through these, built only on mt19937_64's specified bit stream.
#include <cstdint>
#include <random>

namespace trackcover::sim {

// Uniform on the open interval (0, 1) with 53 random bits.
inline double UniformOpen01(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
}

// Box-Muller from two fresh uniforms; stateless so a draw never depends on an earlier call.
double StandardNormal(std::mt19937_64& rng);

// A Poisson(mean) count by inversion of one uniform u in (0, 1): one draw whatever the count,
// so the draws after it stay where they are. For the means a scenario allows (<= 10).
int PoissonCount(double mean, double u);

// Independent, reproducible streams for (seed, purpose, index): runs stay reproducible
// whatever the thread count because no stream is shared.
std::mt19937_64 MakeStream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index = 0);

// Purposes for MakeStream; new ones are appended so existing streams never change.
enum StreamPurpose : std::uint64_t {
  kStreamInitialPositions = 1,
  kStreamTargetTrack = 2,
  kStreamPlanner = 3,
  kStreamSampling = 4,
  kStreamDetections = 5,        // the world's detection and false-alarm draws (index: step)
  kStreamBelief = 6,            // a target belief's prior particles and resampling (index: m)
  kStreamBeliefPredictive = 7,  // PredictiveCoverage's future maneuvers (index: belief)
  kStreamReplan = 8,   // closed-loop planners: the seed of a re-plan's predictive (index: step)
  kStreamMission = 9,  // the closed-loop Monte-Carlo's mission m of a condition: its world's seed
};

}  // namespace trackcover::sim
