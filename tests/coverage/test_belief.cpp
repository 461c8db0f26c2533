// The belief grids f_Xj: mass bookkeeping and moments against the model and sampled tracks.
#include <catch2/catch.hpp>

#include "coverage_support.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

TEST_CASE("f_X1 is the Gaussian: unit mass, its mean and covariance", "[coverage][belief]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::DensityGrid& b = model.Belief(0);
  CHECK(b.Mass() == Approx(1.0).margin(1e-12));
  CHECK(b.Mean().x() == Approx(20.0).margin(1e-9));
  CHECK(b.Mean().y() == Approx(180.0).margin(1e-9));
  CHECK(b.Covariance()(0, 0) == Approx(10.0).epsilon(1e-9));
  CHECK(b.Covariance()(1, 1) == Approx(10.0).epsilon(1e-9));
  CHECK(std::abs(b.Covariance()(0, 1)) < 1e-9);
  // At the mean the density is 1 / (2 pi 10).
  const int ix = static_cast<int>(std::lround((20.0 - b.grid.x0) / b.grid.cell));
  const int iy = static_cast<int>(std::lround((180.0 - b.grid.y0) / b.grid.cell));
  CHECK(b.At(ix, iy) == Approx(1.0 / (2.0 * 3.14159265358979 * 10.0)).epsilon(1e-12));
}

TEST_CASE("belief moments match the model exactly and 10^6 sampled tracks", "[coverage][belief]") {
  // A wide margin keeps every track on the grid, so the moments are those of the whole law.
  const sim::CoverageModel model = testing::PaperCoverageModel(400.0);
  const sim::TargetModel target = testing::PaperTableOneModel();
  const int m = model.NumIntervals();
  REQUIRE(m == 5);
  std::vector<testing::Moments> exact;
  for (int j = 0; j < m; ++j) {
    exact.push_back(testing::AnalyticMoments(target, target.intervals[j].start));
  }

  // Sampled waypoints x_1 .. x_5, as offsets from the exact mean (keeps the sums well scaled).
  constexpr int kTracks = 1000000;
  std::vector<Eigen::Vector2d> s1(m, Eigen::Vector2d::Zero());
  std::vector<Eigen::Vector2d> s2(m, Eigen::Vector2d::Zero());
  std::vector<Eigen::Vector2d> s4(m, Eigen::Vector2d::Zero());
  std::mt19937_64 rng = sim::MakeStream(77, sim::kStreamSampling);
  for (int n = 0; n < kTracks; ++n) {
    const sim::TargetTrack track = sim::SampleTrack(target, rng);
    for (int j = 0; j < m; ++j) {
      const Eigen::Vector2d d = track.waypoints[j] - exact[j].mean;
      const Eigen::Vector2d d2 = d.cwiseProduct(d);
      s1[j] += d;
      s2[j] += d2;
      s4[j] += d2.cwiseProduct(d2);
    }
  }
  for (int j = 0; j < m; ++j) {
    const sim::DensityGrid& b = model.Belief(j);
    INFO("interval " << j);
    CHECK(model.MassReport()[j].mass_lost < 1e-9);
    // Cubic splines reproduce first and second moments, so the recursion keeps them exactly
    // up to the kernel quadrature and the trimmed tails.
    CHECK((b.Mean() - exact[j].mean).norm() < 1e-6 * exact[j].mean.norm());
    CHECK((b.Covariance() - exact[j].cov).norm() < 1e-6 * exact[j].cov.norm());
    // Against the tracks: within 4 standard errors of the sample mean and variance.
    for (int a = 0; a < 2; ++a) {
      const double e1 = s1[j](a) / kTracks;
      const double e2 = s2[j](a) / kTracks;
      const double e4 = s4[j](a) / kTracks;
      const double sample_mean = exact[j].mean(a) + e1;
      const double sample_var = e2 - e1 * e1;
      CHECK(std::abs(b.Mean()(a) - sample_mean) < 4.0 * std::sqrt(e2 / kTracks));
      CHECK(std::abs(b.Covariance()(a, a) - sample_var) <
            4.0 * std::sqrt((e4 - e2 * e2) / kTracks));
    }
  }
}

TEST_CASE("mass that leaves the grid is reported and matches the tracks that left",
          "[coverage][belief]") {
  // A region the target leaves: x in [0, 200] holds only the first two waypoints' mass.
  sim::CoverageSettings settings;
  settings.cell_size = 1.0;
  settings.margin = 10.0;
  const sim::TargetModel target = testing::PaperTableOneModel();
  const sim::Region region{0.0, 200.0, 0.0, 250.0};
  const sim::CoverageModel model = sim::CoverageModel::Build(target, region, settings);

  constexpr int kTracks = 200000;
  std::vector<int> left(model.NumIntervals(), 0);
  std::mt19937_64 rng = sim::MakeStream(78, sim::kStreamSampling);
  const sim::GridGeometry& g = model.Grid();
  auto off_grid = [&](const Eigen::Vector2d& p) {
    // The belief is known at the nodes; a track counts as lost once a waypoint is more than
    // half a cell beyond the outermost nodes.
    return p.x() < g.x0 - 0.5 * g.cell || p.y() < g.y0 - 0.5 * g.cell ||
           p.x() > g.x0 + (g.nx - 0.5) * g.cell || p.y() > g.y0 + (g.ny - 0.5) * g.cell;
  };
  for (int n = 0; n < kTracks; ++n) {
    const sim::TargetTrack track = sim::SampleTrack(target, rng);
    bool gone = false;
    for (int j = 0; j < model.NumIntervals(); ++j) {
      gone = gone || off_grid(track.waypoints[j]);
      left[j] += gone ? 1 : 0;
    }
  }
  double previous = 0.0;
  for (int j = 0; j < model.NumIntervals(); ++j) {
    const sim::BeliefMass& mass = model.MassReport()[j];
    INFO("interval " << j << ": lost " << mass.mass_lost);
    CHECK(mass.mass_on_grid + mass.mass_lost == Approx(1.0).margin(1e-12));
    CHECK(mass.mass_on_grid == Approx(model.Belief(j).Mass()).margin(1e-12));
    CHECK(mass.mass_lost >= previous - 1e-12);  // mass only ever leaves
    previous = mass.mass_lost;
    const double p = static_cast<double>(left[j]) / kTracks;
    const double se = std::sqrt(std::max(p * (1.0 - p), 1.0 / kTracks) / kTracks);
    // Sampling error plus the spline's half-cell blur at the grid's edge.
    CHECK(std::abs(mass.mass_lost - p) < 4.0 * se + 2e-3);
  }
  CHECK(model.MassReport().back().mass_lost > 0.5);  // the test region really loses the target
}
