// CoverageField against the disk integral it tabulates: equal at the nodes, within the
// interpolation error between them, a gradient closer to the exact path's than the stencils'
// own, continuous and the derivative of the value; tables that do not depend on the thread count.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "coverage_support.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/coverage_field.hpp"

using namespace trackcover;

namespace {

// Times across the maneuver intervals, from the compact start to the widest belief.
const std::vector<double> kFieldTimes = {0.5, 4.0, 12.0, 26.0, 33.0, 47.0};

// Points where the marginal has mass: about its mean, out to a few standard deviations.
std::vector<Eigen::Vector2d> PointsNearMass(double t, int count, std::uint64_t seed) {
  const testing::Moments m = testing::AnalyticMoments(testing::PaperTableOneModel(), t);
  const Eigen::Matrix2d spread = m.cov.llt().matrixL();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::Vector2d> points;
  for (int p = 0; p < count; ++p) {
    const Eigen::Vector2d z(normal(rng), normal(rng));
    const Eigen::Vector2d jitter(3.0 * normal(rng), 3.0 * normal(rng));
    points.push_back(m.mean + 1.5 * spread * z + jitter);
  }
  return points;
}

}  // namespace

// r = 5 and 3 m use the stencil tables (1 m cells), 12 m the direct disk sum.
TEST_CASE(
    "coverage field equals the disk integral at the nodes and stays within 1e-3 of its peak "
    "between them",
    "[coverage][field]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::FastCoverage fast(model, kFieldTimes);
  const sim::GridGeometry& grid = model.Grid();
  for (const double r : {5.0, 3.0, 12.0}) {
    const sim::CoverageField field(fast, r);
    REQUIRE(field.NumTimes() == fast.NumTimes());
    REQUIRE(field.Radius() == r);
    for (int k = 0; k < fast.NumTimes(); ++k) {
      double peak = 0.0, at_nodes = 0.0, between = 0.0;
      for (const Eigen::Vector2d& s : PointsNearMass(kFieldTimes[k], 300, 7 + k)) {
        const Eigen::Vector2d node(grid.x0 + grid.cell * std::round((s.x() - grid.x0) / grid.cell),
                                   grid.y0 + grid.cell * std::round((s.y() - grid.y0) / grid.cell));
        const double p = fast.Pd(k, s, r);
        peak = std::max(peak, p);
        at_nodes = std::max(at_nodes, std::abs(field.Pd(k, node) - fast.Pd(k, node, r)));
        between = std::max(between, std::abs(field.Pd(k, s) - p));
      }
      INFO("r = " << r << " m, t = " << kFieldTimes[k] << " s, peak P_d " << peak);
      REQUIRE(peak > 1e-3);
      CHECK(at_nodes <= 1e-6 * peak);  // float tables, summed in another order
      CHECK(between <= 1e-3 * peak);   // measured at most 6.5e-4 (r = 3 m)
    }
  }
}

TEST_CASE("coverage field gradients agree with the exact path's within 0.5% of their peak",
          "[coverage][field]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::FastCoverage fast(model, kFieldTimes);
  for (const double r : {5.0, 3.0}) {
    const sim::CoverageField field(fast, r);
    for (int k : {2, 3, 5}) {
      double peak = 0.0, field_error = 0.0, stencil_error = 0.0;
      for (const Eigen::Vector2d& s : PointsNearMass(kFieldTimes[k], 40, 99 + k)) {
        Eigen::Vector2d exact, stencil, tabulated;
        model.ExactPd(kFieldTimes[k], s, r, &exact);
        fast.Pd(k, s, r, &stencil);
        field.Pd(k, s, &tabulated);
        peak = std::max(peak, exact.norm());
        field_error = std::max(field_error, (tabulated - exact).norm());
        stencil_error = std::max(stencil_error, (stencil - exact).norm());
      }
      INFO("r = " << r << " m, t = " << kFieldTimes[k] << " s, peak |grad| " << peak);
      // Measured: field 0.01-0.2%, the stencils' bilinear lattice 1.5-14% of the peak.
      CHECK(field_error <= 5e-3 * peak);
      CHECK(field_error < stencil_error);
    }
  }
}

TEST_CASE("coverage field gradient is the derivative of its value and continuous across nodes",
          "[coverage][field]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::FastCoverage fast(model, kFieldTimes);
  const sim::CoverageField field(fast, 5.0);
  const sim::GridGeometry& grid = model.Grid();
  const int k = 3;
  double peak = 0.0, derivative_error = 0.0, jump = 0.0;
  for (const Eigen::Vector2d& s : PointsNearMass(kFieldTimes[k], 100, 5)) {
    Eigen::Vector2d g;
    field.Pd(k, s, &g);
    peak = std::max(peak, g.norm());
    const double e = 1e-5;
    const Eigen::Vector2d fd(
        (field.Pd(k, s + Eigen::Vector2d(e, 0.0)) - field.Pd(k, s - Eigen::Vector2d(e, 0.0))) /
            (2 * e),
        (field.Pd(k, s + Eigen::Vector2d(0.0, e)) - field.Pd(k, s - Eigen::Vector2d(0.0, e))) /
            (2 * e));
    derivative_error = std::max(derivative_error, (fd - g).norm());
    // Either side of the node line x = x0 + i h through s's row.
    const double line = grid.x0 + grid.cell * std::round((s.x() - grid.x0) / grid.cell);
    Eigen::Vector2d left, right;
    field.Pd(k, Eigen::Vector2d(line - 1e-9, s.y()), &left);
    field.Pd(k, Eigen::Vector2d(line + 1e-9, s.y()), &right);
    jump = std::max(jump, (left - right).norm());
  }
  REQUIRE(peak > 0.0);
  CHECK(derivative_error <= 1e-6 * peak);
  CHECK(jump <= 1e-6 * peak);
}

TEST_CASE("coverage field tables do not depend on the thread count; far and bad inputs",
          "[coverage][field]") {
  const sim::CoverageModel model = testing::PaperCoverageModel();
  const sim::FastCoverage fast(model, kFieldTimes);
  const sim::CoverageField one(fast, 5.0, 1);
  const sim::CoverageField two(fast, 5.0, 2);
  for (int k = 0; k < fast.NumTimes(); ++k) {
    for (const Eigen::Vector2d& s : PointsNearMass(kFieldTimes[k], 50, 31 + k)) {
      Eigen::Vector2d g1, g2;
      CHECK(one.Pd(k, s, &g1) == two.Pd(k, s, &g2));
      CHECK(g1 == g2);
    }
  }
  CHECK(one.MemoryBytes() == two.MemoryBytes());
  CHECK(static_cast<double>(one.MemoryBytes()) <= sim::CoverageField::EstimateBytes(fast, 5.0));
  Eigen::Vector2d g(1.0, 1.0);
  CHECK(one.Pd(0, Eigen::Vector2d(1e6, -1e6), &g) == 0.0);
  CHECK(g.isZero());
  CHECK(one.Pd(0, Eigen::Vector2d(std::nan(""), 0.0), &g) == 0.0);
  CHECK_THROWS_AS(one.Pd(fast.NumTimes(), Eigen::Vector2d::Zero()), std::out_of_range);
  CHECK_THROWS_AS(sim::CoverageField(fast, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(sim::CoverageField(fast, std::nan("")), std::invalid_argument);
}
