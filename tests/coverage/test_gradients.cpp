// Gradients: the exact path's dP_d/ds and the fast path's, each against central finite
// differences of its own value, and dJ/ds_i(t_k) for a random network trajectory.
#include <catch2/catch.hpp>

#include "coverage_support.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"

using namespace trackcover;

namespace {

const sim::CoverageModel& CachedPaperModel() {
  static const sim::CoverageModel model = testing::PaperCoverageModel();
  return model;
}

template <typename F>
Eigen::Vector2d CentralDifference(F p, const Eigen::Vector2d& s, double eps) {
  const Eigen::Vector2d ex(eps, 0.0);
  const Eigen::Vector2d ey(0.0, eps);
  return {(p(s + ex) - p(s - ex)) / (2.0 * eps), (p(s + ey) - p(s - ey)) / (2.0 * eps)};
}

// Points on the flanks of f_X(t) (p smooth and its gradient well away from zero), in every
// interval, small and large tau, several radii.
std::vector<testing::Query> GradientQueries() {
  const sim::TargetModel target = testing::PaperTableOneModel();
  std::vector<testing::Query> out;
  const double times[] = {0.0, 0.02, 3.0, 10.0, 14.0, 20.0, 27.0, 33.0, 40.0, 44.0, 50.0};
  int k = 0;
  for (double t : times) {
    const testing::Moments m = testing::AnalyticMoments(target, t);
    const double sx = std::sqrt(m.cov(0, 0));
    const double sy = std::sqrt(m.cov(1, 1));
    const double r = (k % 3 == 0) ? 5.0 : (k % 3 == 1 ? 12.0 : 3.0);
    out.push_back({t, m.mean + Eigen::Vector2d(0.7 * sx, -0.4 * sy), r});
    ++k;
  }
  return out;
}

}  // namespace

TEST_CASE("exact gradient equals central differences of the exact P_d to 1e-4",
          "[coverage][gradient]") {
  const sim::CoverageModel& model = CachedPaperModel();
  for (const testing::Query& q : GradientQueries()) {
    Eigen::Vector2d g;
    const double p = model.ExactPd(q.t, q.s, q.r, &g);
    const Eigen::Vector2d fd = CentralDifference(
        [&](const Eigen::Vector2d& s) { return model.ExactPd(q.t, s, q.r); }, q.s, 1e-4);
    INFO("t " << q.t << " r " << q.r << " p " << p << " grad (" << g.x() << ", " << g.y()
              << ") fd (" << fd.x() << ", " << fd.y() << ")");
    REQUIRE(p > 1e-3);
    CHECK(g.allFinite());
    CHECK((g - fd).norm() <= 1e-4 * g.norm());
  }
}

TEST_CASE("fast gradient equals central differences of the fast P_d to 1e-4",
          "[coverage][gradient]") {
  const sim::CoverageModel& model = CachedPaperModel();
  const std::vector<testing::Query> queries = GradientQueries();
  std::vector<double> times;
  for (const auto& q : queries) times.push_back(q.t);
  const sim::FastCoverage fast(model, times);
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const testing::Query& q = queries[k];
    const int kk = static_cast<int>(k);
    Eigen::Vector2d g;
    const double p = fast.Pd(kk, q.s, q.r, &g);
    const Eigen::Vector2d fd =
        CentralDifference([&](const Eigen::Vector2d& s) { return fast.Pd(kk, s, q.r); }, q.s, 1e-6);
    INFO("t " << q.t << " r " << q.r << " p " << p << " grad (" << g.x() << ", " << g.y()
              << ") fd (" << fd.x() << ", " << fd.y() << ")");
    REQUIRE(p > 1e-3);
    CHECK((g - fd).norm() <= 1e-4 * g.norm());
    // The fast gradient is that of a slightly different function, close to the exact one
    // where the disk spans several cells.
    if (q.r >= 5.0) {
      Eigen::Vector2d ge;
      model.ExactPd(q.t, q.s, q.r, &ge);
      CHECK((g - ge).norm() <= 0.03 * ge.norm());
    }
  }
}

TEST_CASE("dJ/ds_i(t_k) of a random network trajectory matches finite differences of J",
          "[coverage][gradient]") {
  const sim::CoverageModel& model = CachedPaperModel();
  const sim::TargetModel target = testing::PaperTableOneModel();
  constexpr int kTimes = 25;
  constexpr int kSensors = 4;
  std::vector<double> times;
  for (int k = 0; k < kTimes; ++k) times.push_back(2.0 * k);
  // Each sensor follows a sampled track with a random offset, so its disks meet the mass.
  std::mt19937_64 rng = sim::MakeStream(9, sim::kStreamSampling);
  sim::NetworkPositions positions(kTimes, std::vector<Eigen::Vector2d>(kSensors));
  for (int i = 0; i < kSensors; ++i) {
    const sim::TargetTrack track = sim::SampleTrack(target, rng);
    for (int k = 0; k < kTimes; ++k) {
      positions[k][i] =
          track.PositionAt(times[k]) +
          Eigen::Vector2d(8.0 * sim::StandardNormal(rng), 8.0 * sim::StandardNormal(rng));
    }
  }
  const std::vector<double> radii = {5.0, 5.0, 8.0, 3.0};

  SECTION("fast objective") {
    const sim::FastCoverage fast(model, times);
    sim::NetworkPositions grad;
    std::vector<double> per_time;
    const double j = fast.Objective(positions, radii, &grad, &per_time);
    REQUIRE(j > 0.01);
    REQUIRE(grad.size() == positions.size());
    double mean = 0.0;
    for (double v : per_time) mean += v / kTimes;
    CHECK(j == Approx(mean).epsilon(1e-12));
    int checked = 0;
    for (int k = 0; k < kTimes; k += 3) {
      for (int i = 0; i < kSensors; ++i) {
        const Eigen::Vector2d fd = CentralDifference(
            [&](const Eigen::Vector2d& s) {
              sim::NetworkPositions moved = positions;
              moved[k][i] = s;
              return fast.Objective(moved, radii);
            },
            positions[k][i], 1e-6);
        if (grad[k][i].norm() < 1e-6) continue;  // that disk sees no mass
        INFO("k " << k << " i " << i);
        CHECK((grad[k][i] - fd).norm() <= 1e-4 * grad[k][i].norm());
        ++checked;
      }
    }
    CHECK(checked >= 10);
  }

  SECTION("exact objective") {
    const std::vector<double> few(times.begin(), times.begin() + 8);
    const sim::NetworkPositions rows(positions.begin(), positions.begin() + 8);
    sim::NetworkPositions grad;
    const double j = model.ExactObjective(few, rows, radii, &grad);
    REQUIRE(j > 0.01);
    int checked = 0;
    for (int k = 0; k < 8; k += 2) {
      for (int i = 0; i < kSensors; ++i) {
        if (grad[k][i].norm() < 1e-6) continue;
        const Eigen::Vector2d fd = CentralDifference(
            [&](const Eigen::Vector2d& s) {
              sim::NetworkPositions moved = rows;
              moved[k][i] = s;
              return model.ExactObjective(few, moved, radii);
            },
            rows[k][i], 1e-4);
        INFO("k " << k << " i " << i);
        CHECK((grad[k][i] - fd).norm() <= 1e-4 * grad[k][i].norm());
        ++checked;
      }
    }
    CHECK(checked >= 6);
  }
}
