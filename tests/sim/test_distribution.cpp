#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "trackcover/sim/distribution.hpp"
#include "trackcover/sim/random.hpp"

using trackcover::sim::ScalarDistribution;

namespace {

// Composite Simpson over [a, b]: the independent path the closed forms are checked against.
template <typename F>
double Integrate(F f, double a, double b, int intervals = 20000) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += f(a + i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

std::vector<ScalarDistribution> Examples() {
  return {ScalarDistribution::Uniform(13.0, 16.0),
          ScalarDistribution::Uniform(-std::numbers::pi / 3, -std::numbers::pi / 6),
          ScalarDistribution::TruncatedNormal(1.0, 2.0, -1.0, 4.0),
          ScalarDistribution::TruncatedNormal(std::numbers::pi, 0.3, 5 * std::numbers::pi / 6,
                                              7 * std::numbers::pi / 6),
          ScalarDistribution::TruncatedNormal(0.0, 1.0, 2.0, 5.0)};  // support in a tail
}

}  // namespace

TEST_CASE("pdfs integrate to one and their CDFs are their integrals", "[distribution]") {
  for (const ScalarDistribution& d : Examples()) {
    CHECK(Integrate([&](double x) { return d.Pdf(x); }, d.low, d.high) ==
          Approx(1.0).epsilon(1e-6));
    const double mid = d.low + 0.37 * d.Width();
    CHECK(d.Cdf(mid) ==
          Approx(Integrate([&](double x) { return d.Pdf(x); }, d.low, mid)).epsilon(1e-6));
    CHECK(d.Cdf(d.low - 1.0) == 0.0);
    CHECK(d.Cdf(d.high) == 1.0);
    CHECK(d.Pdf(d.high + 1e-9) == 0.0);
  }
}

TEST_CASE("closed-form mean and variance agree with quadrature", "[distribution]") {
  for (const ScalarDistribution& d : Examples()) {
    const double mean = Integrate([&](double x) { return x * d.Pdf(x); }, d.low, d.high);
    const double second = Integrate([&](double x) { return x * x * d.Pdf(x); }, d.low, d.high);
    CHECK(d.Mean() == Approx(mean).epsilon(1e-6));
    CHECK(d.Variance() == Approx(second - mean * mean).epsilon(1e-5));
  }
}

TEST_CASE("quantile inverts the CDF", "[distribution]") {
  for (const ScalarDistribution& d : Examples()) {
    for (double u : {1e-6, 0.01, 0.25, 0.5, 0.75, 0.99, 1 - 1e-6}) {
      CHECK(d.Cdf(d.Quantile(u)) == Approx(u).margin(1e-9));
    }
  }
}

TEST_CASE("samples match the mean and variance within sampling error", "[distribution]") {
  std::mt19937_64 rng = trackcover::sim::MakeStream(7, trackcover::sim::kStreamSampling);
  constexpr int kSamples = 200000;
  for (const ScalarDistribution& d : Examples()) {
    double sum = 0.0, sum_sq = 0.0;
    for (int s = 0; s < kSamples; ++s) {
      const double x = d.Sample(rng);
      REQUIRE(x >= d.low);
      REQUIRE(x <= d.high);
      sum += x;
      sum_sq += x * x;
    }
    const double mean = sum / kSamples;
    const double variance = sum_sq / kSamples - mean * mean;
    const double standard_error = std::sqrt(d.Variance() / kSamples);
    CHECK(std::abs(mean - d.Mean()) < 4.0 * standard_error);
    CHECK(variance == Approx(d.Variance()).epsilon(0.02));
  }
}

TEST_CASE("a point mass is allowed and always samples its value", "[distribution]") {
  const ScalarDistribution d = ScalarDistribution::Uniform(12.0, 12.0);
  std::mt19937_64 rng(1);
  CHECK(d.Sample(rng) == 12.0);
  CHECK(d.Cdf(11.999) == 0.0);
  CHECK(d.Cdf(12.0) == 1.0);
  CHECK(d.Mean() == 12.0);
  CHECK(d.Variance() == 0.0);
}

TEST_CASE("streams are reproducible and distinct per purpose and index", "[random]") {
  using trackcover::sim::MakeStream;
  auto a = MakeStream(5, 2, 3);
  auto b = MakeStream(5, 2, 3);
  auto c = MakeStream(5, 2, 4);
  auto d = MakeStream(6, 2, 3);
  const auto first = a();
  CHECK(first == b());
  CHECK(first != c());
  CHECK(first != d());
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) sum += trackcover::sim::StandardNormal(a);
  CHECK(std::abs(sum / 100000) < 4.0 / std::sqrt(100000.0));
}

TEST_CASE("truncated normals far in a tail: pdf, CDF, moments, quantiles and samples",
          "[distribution]") {
  // 13-16 sd above the mean (Phi(b) - Phi(a) rounds to 0 there), the same below it, 40-42 sd
  // out (Phi itself underflows), and 1.5-4.5 sd (where the plain difference was still exact
  // enough): each density is a steep exponential from the end nearer the mean.
  const ScalarDistribution far_tails[] = {
      ScalarDistribution::TruncatedNormal(0.0, 1.0, 13.0, 16.0),
      ScalarDistribution::TruncatedNormal(0.0, 1.0, -16.0, -13.0),
      ScalarDistribution::TruncatedNormal(5.0, 0.5, 25.0, 26.0),
      ScalarDistribution::TruncatedNormal(0.0, 2.0, 3.0, 9.0)};
  std::mt19937_64 rng = trackcover::sim::MakeStream(11, trackcover::sim::kStreamSampling);
  for (const ScalarDistribution& d : far_tails) {
    INFO("mean " << d.mean << ", sd " << d.sd << ", support [" << d.low << ", " << d.high << "]");
    const double near = d.low > d.mean ? d.low : d.high;
    const double alpha = std::abs(near - d.mean) / d.sd;
    // The density at the near end: alpha / sd times the exponential's, to O(1 / alpha^2).
    CHECK(std::isfinite(d.Pdf(near)));
    CHECK(d.Pdf(near) * d.sd / alpha == Approx(1.0).epsilon(2.0 / (alpha * alpha)));
    CHECK(Integrate([&](double x) { return d.Pdf(x); }, d.low, d.high, 200000) ==
          Approx(1.0).epsilon(1e-6));
    const double mid = d.low + 0.37 * d.Width();
    CHECK(d.Cdf(mid) ==
          Approx(Integrate([&](double x) { return d.Pdf(x); }, d.low, mid, 200000)).epsilon(1e-6));
    const double mean = Integrate([&](double x) { return x * d.Pdf(x); }, d.low, d.high, 200000);
    const double second = Integrate([&](double x) { return (x - mean) * (x - mean) * d.Pdf(x); },
                                    d.low, d.high, 200000);
    CHECK(d.Mean() == Approx(mean).epsilon(1e-9));
    CHECK(d.Variance() == Approx(second).epsilon(1e-5));
    for (double u : {1e-9, 0.01, 0.5, 0.99, 1 - 1e-9}) {
      CHECK(d.Cdf(d.Quantile(u)) == Approx(u).margin(1e-9));
    }
    constexpr int kSamples = 100000;
    double sum = 0.0;
    for (int s = 0; s < kSamples; ++s) {
      const double x = d.Sample(rng);
      REQUIRE(x >= d.low);
      REQUIRE(x <= d.high);
      sum += x;
    }
    CHECK(std::abs(sum / kSamples - d.Mean()) < 4.0 * std::sqrt(d.Variance() / kSamples));
  }
}
