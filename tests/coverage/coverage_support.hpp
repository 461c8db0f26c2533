#pragma once
// Shared by the coverage tests: the paper's coverage model, analytic moments of the target
// model, and detection probabilities estimated from sampled tracks. The paper's scenario is
// support/paper_fig5.hpp's PaperFig5Scenario().
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "support/paper_fig5.hpp"
#include "support/paper_model.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/random.hpp"
#include "trackcover/sim/scenario.hpp"
#include "trackcover/sim/target_model.hpp"

namespace trackcover::testing {

inline const sim::Region kPaperRegion{0.0, 600.0, -150.0, 300.0};

// The coverage model of Table I, 1 m cells, on paper_fig5's region unless told.
inline sim::CoverageModel PaperCoverageModel(double margin = 60.0,
                                             const sim::Region& region = kPaperRegion) {
  sim::CoverageSettings settings;
  settings.cell_size = 1.0;
  settings.margin = margin;
  return sim::CoverageModel::Build(PaperTableOneModel(), region, settings);
}

// E[g(X)] for a scalar pdf by a fine midpoint rule over its support (point masses exactly).
template <typename G>
double Expect(const sim::ScalarDistribution& d, G g) {
  if (!(d.high > d.low)) return g(d.low);
  constexpr int kNodes = 4000;
  double sum = 0.0;
  double mass = 0.0;
  for (int i = 0; i < kNodes; ++i) {
    const double x = d.low + (i + 0.5) / kNodes * (d.high - d.low);
    const double p = d.Pdf(x);
    sum += p * g(x);
    mass += p;
  }
  return sum / mass;
}

struct Moments {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
};

// Exact mean and covariance of X(t): X_{j+1} = X_j + dt V_j u(T_j), all independent.
inline Moments AnalyticMoments(const sim::TargetModel& model, double t) {
  Moments m{model.initial_mean, model.initial_covariance};
  for (const sim::ManeuverInterval& in : model.intervals) {
    if (t <= in.start) break;
    const double tau = std::min(t, in.end) - in.start;
    const double ev = Expect(in.speed, [](double v) { return v; });
    const double ev2 = Expect(in.speed, [](double v) { return v * v; });
    const Eigen::Vector2d eu(Expect(in.heading, [](double a) { return std::cos(a); }),
                             Expect(in.heading, [](double a) { return std::sin(a); }));
    Eigen::Matrix2d euu;
    euu(0, 0) = Expect(in.heading, [](double a) { return std::cos(a) * std::cos(a); });
    euu(1, 1) = Expect(in.heading, [](double a) { return std::sin(a) * std::sin(a); });
    euu(0, 1) = euu(1, 0) = Expect(in.heading, [](double a) { return std::cos(a) * std::sin(a); });
    m.mean += tau * ev * eu;
    m.cov += tau * tau * (ev2 * euu - ev * ev * eu * eu.transpose());
  }
  return m;
}

struct Query {
  double t = 0.0;
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  double r = 0.0;
};

struct SampledP {
  double p = 0.0;
  double se = 0.0;  // binomial standard error
};

// Fraction of `tracks` sampled tracks with |x(t) - s| <= r, for every query at once.
inline std::vector<SampledP> SampleDetection(const sim::TargetModel& model,
                                             const std::vector<Query>& queries, int tracks,
                                             std::uint64_t seed) {
  std::vector<long> hits(queries.size(), 0);
  std::mt19937_64 rng = sim::MakeStream(seed, sim::kStreamSampling);
  for (int n = 0; n < tracks; ++n) {
    const sim::TargetTrack track = sim::SampleTrack(model, rng);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      if ((track.PositionAt(queries[q].t) - queries[q].s).norm() <= queries[q].r) ++hits[q];
    }
  }
  std::vector<SampledP> out;
  for (long h : hits) {
    const double p = static_cast<double>(h) / tracks;
    out.push_back({p, std::sqrt(std::max(p * (1.0 - p), 1.0 / tracks) / tracks)});
  }
  return out;
}

}  // namespace trackcover::testing
