// Regularised resampling (target_belief.cpp, TargetBelief::Regularise): a belief that sees its
// target step after step keeps finding it, and resampling parts the copies' velocities
// without moving them or leaving the interval's support.
#include <catch2/catch.hpp>
#include <set>

#include "trackcover/sim/random.hpp"
#include "trackcover/sim/target_belief.hpp"

using namespace trackcover;

namespace {

// One 10 s interval: x1 ~ N(0, 4 I), heading within 0.3 rad of +x, speed 8-12 m/s.
sim::TargetModel StraightModel() {
  sim::TargetModel model;
  model.initial_covariance = 4.0 * Eigen::Matrix2d::Identity();
  sim::ManeuverInterval in;
  in.start = 0.0;
  in.end = 10.0;
  in.heading = sim::ScalarDistribution::Uniform(-0.3, 0.3);
  in.speed = sim::ScalarDistribution::Uniform(8.0, 12.0);
  model.intervals = {in};
  return model;
}

}  // namespace

TEST_CASE("belief: a target seen at every step stays inside the belief", "[belief]") {
  // A sensor of radius 1.5 m on the target every 0.1 s (pd 1): every report is a detection.
  // Each keeps only the particles within 1.5 m, so without parting the copies' velocities the
  // few left drift off the target within the interval and later reports find none there
  // (4 of these 6 seeds: 10-35 impossible updates, the mean 1.6-3.6 m off at 10 s).
  const sim::TargetModel model = StraightModel();
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    std::mt19937_64 track_rng = sim::MakeStream(seed, sim::kStreamTargetTrack);
    const sim::TargetTrack track = sim::SampleTrack(model, track_rng);
    sim::TargetBelief belief(model, {}, sim::MakeStream(seed, sim::kStreamBelief));
    for (int k = 1; k <= 100; ++k) {
      const double t = 0.1 * k;
      belief.PredictTo(t);
      sim::Look look;
      look.position = track.PositionAt(t) + Eigen::Vector2d(0.6, -0.3);  // off-centre
      look.radius = 1.5;
      look.detected = true;
      belief.Update(std::vector<sim::Look>{look});
    }
    INFO("seed " << seed << ": " << belief.ImpossibleUpdates() << " impossible updates, mean "
                 << (belief.MeanPosition() - track.PositionAt(10.0)).norm() << " m off");
    CHECK(belief.ImpossibleUpdates() == 0);
    CHECK((belief.MeanPosition() - track.PositionAt(10.0)).norm() < 2.0);
  }
}

TEST_CASE("belief: resampling parts the copies' velocities, not their positions", "[belief]") {
  const sim::TargetModel model = StraightModel();
  sim::BeliefSettings settings;
  settings.particles = 1000;
  sim::TargetBelief belief(model, settings, sim::MakeStream(4, sim::kStreamBelief));
  belief.PredictTo(2.0);
  sim::Look look;
  look.position = belief.MeanPosition();
  look.radius = 3.0;
  look.detected = true;
  belief.Update(std::vector<sim::Look>{look});  // keeps the ~10% inside: resamples
  REQUIRE(belief.Resamplings() == 1);
  std::set<std::pair<double, double>> positions, velocities;
  for (const sim::Particle& p : belief.Particles()) {
    CHECK((p.position - look.position).norm() <= look.radius);  // the disk's, unmoved
    CHECK(p.heading >= -0.3);
    CHECK(p.heading <= 0.3);
    CHECK(p.speed >= 8.0);
    CHECK(p.speed <= 12.0);
    positions.insert({p.position.x(), p.position.y()});
    velocities.insert({p.heading, p.speed});
  }
  // Copies share a position; every copy has a velocity of its own.
  CHECK(positions.size() < 300);
  CHECK(velocities.size() == 1000);
}
