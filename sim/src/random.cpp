#include "trackcover/sim/random.hpp"

#include <cmath>
#include <numbers>

namespace trackcover::sim {

double StandardNormal(std::mt19937_64& rng) {
  const double u1 = UniformOpen01(rng);
  const double u2 = UniformOpen01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

int PoissonCount(double mean, double u) {
  if (!(mean > 0.0)) return 0;
  // Sum the pmf until it passes u; the cap only guards against the CDF's rounding below 1.
  constexpr int kMaxCount = 10000;
  double p = std::exp(-mean);
  double cdf = p;
  int k = 0;
  while (u > cdf && k < kMaxCount) {
    ++k;
    p *= mean / k;
    cdf += p;
    if (p == 0.0 && cdf < u) break;  // the tail underflowed: u sits in the rounding gap
  }
  return k;
}

namespace {
// splitmix64 finaliser: decorrelates nearby (seed, purpose, index) triples.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::mt19937_64 MakeStream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index) {
  const std::uint64_t key = Mix(Mix(Mix(seed) ^ purpose) ^ index);
  std::seed_seq seq{static_cast<std::uint32_t>(key), static_cast<std::uint32_t>(key >> 32),
                    static_cast<std::uint32_t>(purpose), static_cast<std::uint32_t>(index)};
  return std::mt19937_64(seq);
}

}  // namespace trackcover::sim
