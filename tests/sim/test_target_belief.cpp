// TargetBelief: prediction against the sampled track, Bayes' rule against posteriors known in
// closed form, the empty look against the exact P_d, systematic resampling's counts, several
// targets' others_silent, determinism, and the predictive against the prior's FastCoverage.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "support/paper_model.hpp"
#include "support/workload.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_belief.hpp"

using namespace trackcover;

namespace {

constexpr double kPi = std::numbers::pi;

// Starts at the origin (a near point mass), speed 10 m/s, heading uniform on the circle: at
// t = 1 the target is on the circle of radius 10, its heading the angle there.
sim::TargetModel RingModel() {
  sim::TargetModel model;
  model.initial_mean = Eigen::Vector2d::Zero();
  model.initial_covariance = 1e-12 * Eigen::Matrix2d::Identity();
  sim::ManeuverInterval in;
  in.start = 0.0;
  in.end = 10.0;
  in.heading = sim::ScalarDistribution::Uniform(-kPi, kPi);
  in.speed = sim::ScalarDistribution::Uniform(10.0, 10.0);
  model.intervals = {in};
  return model;
}

sim::TargetBelief MakeBelief(const sim::TargetModel& model, int particles, std::uint64_t seed,
                             double threshold = 0.5) {
  sim::BeliefSettings settings;
  settings.particles = particles;
  settings.resample_threshold = threshold;
  return sim::TargetBelief(model, settings, sim::MakeStream(seed, sim::kStreamBelief, 0));
}

sim::Look LookAt(Eigen::Vector2d s, double r, double pd, bool detected, double rate = 0.0) {
  sim::Look look;
  look.position = s;
  look.radius = r;
  look.detection_probability = pd;
  look.false_alarm_rate = rate;
  look.detected = detected;
  return look;
}

double WeightedMean(const sim::TargetBelief& b, double (*f)(const sim::Particle&)) {
  double s = 0.0;
  for (const sim::Particle& p : b.Particles()) s += p.weight * f(p);
  return s;
}

// Table I's prior on 1 m cells over `region` plus 20 m: the exact P_d the beliefs are held to.
sim::CoverageModel PaperPrior(const sim::Region& region) {
  sim::CoverageSettings settings;
  settings.cell_size = 1.0;
  settings.margin = 20.0;
  return sim::CoverageModel::Build(testing::PaperTableOneModel(), region, settings);
}

// The standard error of a weighted particle average of a quantity with variance `var`.
double StandardError(const sim::TargetBelief& b, double var) {
  return std::sqrt(var / b.EffectiveSampleSize());
}

}  // namespace

TEST_CASE("belief: one particle flies the track SampleTrack draws from the same stream",
          "[belief]") {
  // The draw order (x1, then heading and speed per interval) is SampleTrack's, so with one
  // particle and no update the prediction is the sampled track, maneuvers included.
  const sim::TargetModel model = testing::PaperTableOneModel();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    sim::TargetBelief belief = MakeBelief(model, 1, seed);
    std::mt19937_64 rng = sim::MakeStream(seed, sim::kStreamBelief, 0);
    const sim::TargetTrack track = sim::SampleTrack(model, rng);
    for (double t : {0.0, 3.5, 10.0, 10.0, 17.25, 30.0, 49.9, 50.0, 55.0}) {
      belief.PredictTo(t);
      const Eigen::Vector2d expected = track.PositionAt(t);
      CHECK((belief.Particles()[0].position - expected).norm() < 1e-9);
      CHECK(belief.Time() == t);
    }
  }
  sim::TargetBelief belief = MakeBelief(model, 4, 1);
  belief.PredictTo(5.0);
  CHECK_THROWS_AS(belief.PredictTo(4.0), std::invalid_argument);
  CHECK_THROWS_AS(belief.PredictTo(std::nan("")), std::invalid_argument);
}

TEST_CASE("belief: Bayes' rule on the ring matches the closed-form posterior", "[belief]") {
  // A disk of radius 5 centred at (10, 0) holds the ring's headings |theta| <= alpha with
  // cos alpha = 7/8, prior mass alpha / pi. The posterior is piecewise uniform in theta.
  const double alpha = std::acos(7.0 / 8.0);
  const double prior_in = alpha / kPi;
  const int n = testing::FullOrSlice(40000, 8000);
  const Eigen::Vector2d s(10.0, 0.0);
  auto cos_heading = [](const sim::Particle& p) { return std::cos(p.heading); };

  SECTION("an empty look with pd = 1 leaves no mass in the disk") {
    sim::TargetBelief belief = MakeBelief(RingModel(), n, 7);
    belief.PredictTo(1.0);
    belief.Update(std::vector<sim::Look>{LookAt(s, 5.0, 1.0, false)});
    CHECK(belief.ProbabilityInDisk(s, 5.0) == 0.0);
    // Uniform on |theta| > alpha: E cos = -2 sin alpha / (2 pi - 2 alpha), Var cos <= 1.
    const double expected = -std::sin(alpha) / (kPi - alpha);
    CHECK(std::abs(WeightedMean(belief, cos_heading) - expected) <
          4.0 * StandardError(belief, 0.5));
  }
  SECTION("pd = 0.9 with false alarms: empty look and detection") {
    const double pd = 0.9;
    const double rate = 0.05;
    const double silent = std::exp(-rate);  // no false alarm
    for (bool detected : {false, true}) {
      sim::TargetBelief belief = MakeBelief(RingModel(), n, 11);
      belief.PredictTo(1.0);
      belief.Update(std::vector<sim::Look>{LookAt(s, 5.0, pd, detected, rate)});
      const double l_in = detected ? 1.0 - silent * (1.0 - pd) : silent * (1.0 - pd);
      const double l_out = detected ? 1.0 - silent : silent;
      const double post_in = l_in * prior_in / (l_in * prior_in + l_out * (1.0 - prior_in));
      const double got = belief.ProbabilityInDisk(s, 5.0);
      INFO("detected " << detected << ": " << got << " vs " << post_in);
      CHECK(std::abs(got - post_in) < 4.0 * StandardError(belief, post_in * (1.0 - post_in)));
    }
  }
}

TEST_CASE("belief: after an empty look, other disks hold P_d / (1 - P_d(looked))", "[belief]") {
  // Table I's model at t = 6 s; ExactPd is the exact prior P_d, independent of the particles.
  const sim::TargetModel model = testing::PaperTableOneModel();
  const sim::CoverageModel prior = PaperPrior(sim::Region{0.0, 150.0, 60.0, 200.0});
  const double t = 6.0;
  // Near the mean at t (x ~ 20 + 14.5 t cos(-pi/4), y ~ 180 + 14.5 t sin(-pi/4)).
  const Eigen::Vector2d mean(20.0 + 61.5, 180.0 - 61.5);
  const Eigen::Vector2d looked = mean;
  const std::vector<Eigen::Vector2d> others = {mean + Eigen::Vector2d(11.0, 0.0),
                                               mean + Eigen::Vector2d(-7.0, 9.0),
                                               mean + Eigen::Vector2d(0.0, -12.0)};
  const double r = 5.0;
  const double pd_looked = prior.ExactPd(t, looked, r);
  REQUIRE(pd_looked > 0.05);
  sim::TargetBelief belief = MakeBelief(model, testing::FullOrSlice(40000, 8000), 3);
  belief.PredictTo(t);
  belief.Update(std::vector<sim::Look>{LookAt(looked, r, 1.0, false)});
  CHECK(belief.ProbabilityInDisk(looked, r) == 0.0);
  for (const Eigen::Vector2d& c : others) {
    const double expected = prior.ExactPd(t, c, r) / (1.0 - pd_looked);
    const double got = belief.ProbabilityInDisk(c, r);
    INFO("disk at " << c.transpose() << ": " << got << " vs " << expected);
    REQUIRE(expected > 0.01);
    CHECK(std::abs(got - expected) < 4.0 * StandardError(belief, expected * (1.0 - expected)));
  }
}

// The update visits only the particles binned near an empty look's disk; the reference here
// multiplies every particle by every look's likelihood, as written in docs/belief.md, in look
// order. Looks through the cloud, far from it, on its edge, with and without false alarms and
// detections: the weights must agree to the bit.
TEST_CASE("belief: the binned update gives every weight of the full product to the bit",
          "[belief]") {
  sim::TargetModel model = RingModel();
  model.initial_covariance = 400.0 * Eigen::Matrix2d::Identity();
  sim::TargetBelief belief = MakeBelief(model, 3000, 17, 1e-9);  // 1e-9: never resamples
  belief.PredictTo(0.7);
  const std::vector<sim::Particle> before(belief.Particles().begin(), belief.Particles().end());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> place(-60.0, 60.0), radius(0.5, 9.0);
  std::vector<sim::Look> looks;
  for (int i = 0; i < 40; ++i) {
    looks.push_back(LookAt({place(rng), place(rng)}, radius(rng), i % 3 == 0 ? 0.8 : 1.0, false));
  }
  // Disks whose edge passes exactly through a particle, on either axis.
  const Eigen::Vector2d edge = before[7].position;
  looks.push_back(LookAt(edge + Eigen::Vector2d(4.0, 0.0), 4.0, 1.0, false));
  looks.push_back(LookAt(edge - Eigen::Vector2d(0.0, 2.5), 2.5, 1.0, false));
  looks.push_back(LookAt({500.0, -500.0}, 5.0, 1.0, false));      // far from every particle
  looks.push_back(LookAt({3.0, -2.0}, 6.0, 0.9, true));           // a detection
  looks.push_back(LookAt({-20.0, 10.0}, 5.0, 1.0, false, 0.01));  // false alarms possible
  looks.push_back(LookAt({-1e6, 1e6}, 0.5, 1.0, false));          // far off, tiny
  // The posterior weights by the formula, and how many differ from a belief's.
  const auto mismatches = [&](const sim::TargetBelief& updated, std::span<const sim::Look> seen) {
    std::vector<double> posterior(before.size());
    double total = 0.0;
    for (std::size_t k = 0; k < before.size(); ++k) {
      double l = 1.0;
      for (const sim::Look& look : seen) {
        const bool inside =
            (before[k].position - look.position).squaredNorm() <= look.radius * look.radius;
        const double silent =
            std::exp(-look.false_alarm_rate) * (inside ? 1.0 - look.detection_probability : 1.0);
        l *= look.detected ? 1.0 - silent : silent;
      }
      posterior[k] = l * before[k].weight;
      total += posterior[k];
    }
    REQUIRE(total > 0.0);
    int differ = 0;
    for (std::size_t k = 0; k < before.size(); ++k) {
      if (updated.Particles()[k].weight != posterior[k] * (1.0 / total)) ++differ;
    }
    return differ;
  };
  sim::TargetBelief all = belief;
  all.Update(looks);
  REQUIRE(all.Resamplings() == 0);
  CHECK(mismatches(all, looks) == 0);
  // The looks did remove mass: the comparison is not of untouched weights.
  const auto emptied = std::count_if(all.Particles().begin(), all.Particles().end(),
                                     [](const sim::Particle& p) { return p.weight == 0.0; });
  CHECK(emptied > 100);
  // Looks that are all empty and local: every one takes the binned path.
  const std::span<const sim::Look> empty_looks(looks.data(), 43);
  sim::TargetBelief local = belief;
  local.Update(empty_looks);
  CHECK(mismatches(local, empty_looks) == 0);
}

TEST_CASE("belief: systematic resampling copies particle i N w_i times, rounded", "[belief]") {
  // threshold 1: any unequal weights resample. The ring's particles have distinct positions,
  // so copies are recognised by position.
  const int n = 1000;
  sim::TargetBelief belief = MakeBelief(RingModel(), n, 5, 1.0);
  belief.PredictTo(1.0);
  std::map<std::pair<double, double>, double> weight_of;
  const sim::Look look = LookAt({10.0, 0.0}, 5.0, 0.7, true);
  const double l_in = 0.7;
  double total = 0.0;
  for (const sim::Particle& p : belief.Particles()) {
    const bool in = (p.position - look.position).norm() <= look.radius;
    total += p.weight * (in ? l_in : 0.0);
  }
  for (const sim::Particle& p : belief.Particles()) {
    const bool in = (p.position - look.position).norm() <= look.radius;
    weight_of[{p.position.x(), p.position.y()}] = p.weight * (in ? l_in : 0.0) / total;
  }
  belief.Update(std::vector<sim::Look>{look});
  CHECK(belief.Resamplings() == 1);
  CHECK(belief.EffectiveSampleSize() == Approx(n).epsilon(1e-12));
  std::map<std::pair<double, double>, int> copies;
  for (const sim::Particle& p : belief.Particles()) {
    CHECK(p.weight == 1.0 / n);
    ++copies[{p.position.x(), p.position.y()}];
  }
  for (const auto& [key, w] : weight_of) {
    const int c = copies.count(key) ? copies[key] : 0;
    CHECK(c >= std::floor(n * w - 1e-9));
    CHECK(c <= std::ceil(n * w + 1e-9));
  }
}

TEST_CASE("belief: others_silent explains a report by the other target", "[belief]") {
  // Target 0 is spread on the ring (mass q0 in the disk), target 1 sits in the disk's centre.
  sim::TargetModel still = RingModel();
  still.initial_mean = Eigen::Vector2d(10.0, 0.0);
  still.intervals[0].speed = sim::ScalarDistribution::Uniform(0.0, 0.0);
  const Eigen::Vector2d s(10.0, 0.0);
  std::vector<sim::TargetBelief> beliefs = {MakeBelief(RingModel(), 4000, 1),
                                            MakeBelief(still, 500, 2)};
  for (auto& b : beliefs) b.PredictTo(1.0);
  const double q0 = beliefs[0].ProbabilityInDisk(s, 5.0);
  REQUIRE(beliefs[1].ProbabilityInDisk(s, 5.0) == Approx(1.0).epsilon(1e-12));

  SECTION("pd = 1: target 1 surely reports, so the detection says nothing about target 0") {
    std::vector<sim::TargetBelief> updated = beliefs;
    sim::UpdateBeliefs(updated, std::vector<sim::Look>{LookAt(s, 5.0, 1.0, true)});
    CHECK(updated[0].ProbabilityInDisk(s, 5.0) == Approx(q0).epsilon(1e-12));
    // Alone, the same detection puts target 0 in the disk.
    sim::TargetBelief alone = beliefs[0];
    alone.Update(std::vector<sim::Look>{LookAt(s, 5.0, 1.0, true)});
    CHECK(alone.ProbabilityInDisk(s, 5.0) == Approx(1.0).epsilon(1e-12));
  }
  SECTION("pd = 0.5: the likelihood ratio in/out is (1 - 0.5 os) / (1 - os), os = 0.5") {
    std::vector<sim::TargetBelief> updated = beliefs;
    sim::UpdateBeliefs(updated, std::vector<sim::Look>{LookAt(s, 5.0, 0.5, true)});
    const double l_in = 0.75, l_out = 0.5;
    CHECK(updated[0].ProbabilityInDisk(s, 5.0) ==
          Approx(l_in * q0 / (l_in * q0 + l_out * (1.0 - q0))).epsilon(1e-12));
  }
  SECTION("an impossible report keeps the weights and is counted, no NaN") {
    // pd = 1, no false alarm, target 1 in the disk: an empty look cannot happen.
    std::vector<sim::TargetBelief> updated = beliefs;
    sim::UpdateBeliefs(updated, std::vector<sim::Look>{LookAt(s, 5.0, 1.0, false)});
    // Target 0 sees others_silent = 0 (target 1 surely reports): impossible for it too.
    for (const sim::TargetBelief& b : updated) {
      CHECK(b.ImpossibleUpdates() == 1);
      CHECK(b.Resamplings() == 0);
    }
    for (const sim::Particle& p : updated[1].Particles()) CHECK(p.weight == 1.0 / 500);
    CHECK(updated[0].ProbabilityInDisk(s, 5.0) == Approx(q0).epsilon(1e-12));
  }
  std::vector<sim::TargetBelief> apart = beliefs;
  apart[1].PredictTo(2.0);
  CHECK_THROWS_AS(sim::UpdateBeliefs(apart, std::vector<sim::Look>{LookAt(s, 5.0, 1.0, true)}),
                  std::invalid_argument);
}

TEST_CASE("belief: the same seed gives the same particles and predictive, whatever the threads",
          "[belief]") {
  const sim::TargetModel model = testing::PaperTableOneModel();
  auto run = [&] {
    sim::TargetBelief b = MakeBelief(model, 3000, 9);
    for (int k = 1; k <= 30; ++k) {
      b.PredictTo(0.5 * k);
      const Eigen::Vector2d c = model.initial_mean + Eigen::Vector2d(7.0 * k, -7.0 * k);
      b.Update(std::vector<sim::Look>{LookAt(c, 8.0, 0.9, k % 7 == 0, 0.01)});
    }
    return b;
  };
  const sim::TargetBelief a = run();
  const sim::TargetBelief b = run();
  CHECK(a.Resamplings() > 0);
  REQUIRE(a.Particles().size() == b.Particles().size());
  for (std::size_t i = 0; i < a.Particles().size(); ++i) {
    CHECK(a.Particles()[i].position == b.Particles()[i].position);
    CHECK(a.Particles()[i].weight == b.Particles()[i].weight);
  }
  sim::GridGeometry grid;
  grid.x0 = -50.0;
  grid.y0 = -100.0;
  grid.cell = 2.0;
  grid.nx = 400;
  grid.ny = 200;
  std::vector<double> times;
  for (int k = 0; k <= 40; ++k) times.push_back(15.0 + 0.75 * k);
  const std::vector<sim::TargetBelief> beliefs = {a};
  const sim::FastCoverage one = sim::PredictiveCoverage(beliefs, grid, times, 4, 1);
  const sim::FastCoverage two = sim::PredictiveCoverage(beliefs, grid, times, 4, 2);
  const sim::FastCoverage other_seed = sim::PredictiveCoverage(beliefs, grid, times, 5, 1);
  bool differs = false;
  for (int k = 0; k < one.NumTimes(); ++k) {
    CHECK(one.Density(k).values == two.Density(k).values);
    differs = differs || one.Density(k).values != other_seed.Density(k).values;
  }
  CHECK(differs);  // after t = 20 s the future maneuvers come from the seed
  CHECK_THROWS_AS(sim::PredictiveCoverage(beliefs, grid, {10.0}, 4), std::invalid_argument);
  CHECK_THROWS_AS(sim::PredictiveCoverage(beliefs, grid, {51.0}, 4), std::invalid_argument);
}

TEST_CASE("belief: the predictive of an un-updated belief is the prior's P_d", "[belief]") {
  const sim::TargetModel model = testing::PaperTableOneModel();
  const sim::CoverageModel prior = PaperPrior(sim::Region{0.0, 400.0, -50.0, 250.0});
  const std::vector<double> times = {0.0, 4.0, 13.0, 27.0};
  const sim::FastCoverage fast(prior, times);
  const int n = testing::FullOrSlice(40000, 8000);
  const std::vector<sim::TargetBelief> beliefs = {MakeBelief(model, n, 21)};
  const sim::FastCoverage predictive = sim::PredictiveCoverage(beliefs, prior.Grid(), times, 8, 2);
  CHECK(predictive.PdBound() == 1.0);
  int compared = 0;
  for (int k = 0; k < fast.NumTimes(); ++k) {
    const Eigen::Vector2d centre = predictive.Density(k).Mean();
    for (const Eigen::Vector2d& offset :
         {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(6.0, -4.0), Eigen::Vector2d(-9.0, 3.0)}) {
      const Eigen::Vector2d s = centre + offset;
      const double p = fast.Pd(k, s, 6.0);
      if (p < 0.02) continue;
      const double q = predictive.Pd(k, s, 6.0);
      // Sampling error, and the deposit's blur (h^2 / 3 per axis) as a small bias.
      INFO("t " << times[k] << " s " << s.transpose() << ": " << q << " vs " << p);
      CHECK(std::abs(q - p) < 4.0 * std::sqrt(p * (1.0 - p) / n) + 0.004);
      ++compared;
    }
  }
  CHECK(compared >= 8);
}

TEST_CASE("belief: the predictive discounted by planned looks keeps what they would not see",
          "[belief]") {
  // A target that does not move (10^-9 m/s), so each particle stays where the belief has it and
  // what a look sees is the belief's own mass in its disk.
  sim::TargetModel model;
  model.initial_mean = {100.0, 100.0};
  model.initial_covariance = 25.0 * Eigen::Matrix2d::Identity();
  sim::ManeuverInterval still;
  still.start = 0.0;
  still.end = 10.0;
  still.heading = sim::ScalarDistribution::Uniform(-std::numbers::pi, std::numbers::pi);
  still.speed = sim::ScalarDistribution::Uniform(0.0, 1e-9);
  model.intervals = {still};
  const std::vector<sim::TargetBelief> beliefs = {MakeBelief(model, 20000, 3)};
  sim::GridGeometry grid;
  grid.x0 = 50.0;
  grid.y0 = 50.0;
  grid.cell = 1.0;
  grid.nx = 101;
  grid.ny = 101;
  const std::vector<double> times = {1.0, 2.0, 3.0, 4.0};
  // A certain look at the mean at t = 2, a half-sure one beside it at t = 3 (disjoint disks).
  const Eigen::Vector2d first(100.0, 100.0), second(110.0, 100.0);
  const std::vector<std::vector<sim::Look>> looks = {
      {}, {LookAt(first, 5.0, 1.0, false)}, {LookAt(second, 4.0, 0.5, false)}, {}};
  const sim::FastCoverage plain = sim::PredictiveCoverage(beliefs, grid, times, 7, 1);
  const sim::FastCoverage discounted = sim::PredictiveCoverage(beliefs, grid, times, 7, 1, looks);
  // Up to and at the first look nothing is discounted: the same bits.
  for (int k = 0; k < 2; ++k) CHECK(discounted.Density(k).values == plain.Density(k).values);
  // After it, the certain look's disk is empty (inside the deposit's blur of two cells) ...
  CHECK(plain.Pd(2, first, 2.5) > 0.1);
  CHECK(std::abs(discounted.Pd(2, first, 2.5)) < 1e-6);
  // ... and the mass left is what neither look would see: 1 - P(first disk) - 0.5 P(second).
  const double p_first = beliefs[0].ProbabilityInDisk(first, 5.0);
  const double p_second = beliefs[0].ProbabilityInDisk(second, 4.0);
  REQUIRE(p_first > 0.3);
  REQUIRE(p_second > 0.01);
  const double plain_mass = plain.Density(3).Mass();
  INFO("mass " << discounted.Density(2).Mass() / plain_mass << " and "
               << discounted.Density(3).Mass() / plain_mass << " of the plain predictive's");
  CHECK(discounted.Density(2).Mass() / plain.Density(2).Mass() ==
        Approx(1.0 - p_first).epsilon(1e-5));
  CHECK(discounted.Density(3).Mass() / plain_mass ==
        Approx(1.0 - p_first - 0.5 * p_second).epsilon(1e-5));
  // Far from both looks the predictive is the plain one.
  CHECK(discounted.Pd(3, {80.0, 80.0}, 5.0) == Approx(plain.Pd(3, {80.0, 80.0}, 5.0)));
  const std::vector<std::vector<sim::Look>> too_few(3);
  CHECK_THROWS_AS(sim::PredictiveCoverage(beliefs, grid, times, 7, 1, too_few),
                  std::invalid_argument);
}
