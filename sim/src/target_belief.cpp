// TargetBelief: a bootstrap particle filter over one target's Markov motion (docs/belief.md).
#include "trackcover/sim/target_belief.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "belief_likelihood.hpp"
#include "coverage/belief_build.hpp"
#include "trackcover/sim/random.hpp"

namespace trackcover::sim {

TargetBelief::TargetBelief(const TargetModel& model, const BeliefSettings& settings,
                           std::mt19937_64 rng)
    : model_(model), settings_(settings), rng_(std::move(rng)) {
  coverage_detail::CheckTargetModel(model_);
  if (settings_.particles < 1) {
    throw std::invalid_argument("TargetBelief: at least one particle is needed, got " +
                                std::to_string(settings_.particles));
  }
  if (!(settings_.resample_threshold > 0.0 && settings_.resample_threshold <= 1.0)) {
    throw std::invalid_argument("TargetBelief: resample_threshold must be in (0, 1]");
  }
  time_ = model_.intervals.front().start;
  const Eigen::Matrix2d l = model_.initial_covariance.llt().matrixL();
  const ManeuverInterval& first = model_.intervals.front();
  const double w = 1.0 / settings_.particles;
  particles_.resize(static_cast<std::size_t>(settings_.particles));
  // The draw order of SampleTrack (x1, then heading, speed) particle by particle.
  for (Particle& p : particles_) {
    Eigen::Vector2d z;
    z.x() = StandardNormal(rng_);
    z.y() = StandardNormal(rng_);
    p.position = model_.initial_mean + l * z;
    p.heading = first.heading.Sample(rng_);
    p.speed = first.speed.Sample(rng_);
    p.weight = w;
  }
}

double TargetBelief::Time() const {
  return time_;
}
const TargetModel& TargetBelief::Model() const {
  return model_;
}
std::span<const Particle> TargetBelief::Particles() const {
  return particles_;
}
int TargetBelief::Resamplings() const {
  return resamplings_;
}
int TargetBelief::ImpossibleUpdates() const {
  return impossible_updates_;
}
const BeliefSettings& TargetBelief::Settings() const {
  return settings_;
}

double TargetBelief::EffectiveSampleSize() const {
  double s = 0.0;
  for (const Particle& p : particles_) s += p.weight * p.weight;
  return s > 0.0 ? 1.0 / s : 0.0;
}

Eigen::Vector2d TargetBelief::MeanPosition() const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const Particle& p : particles_) m += p.weight * p.position;
  return m;
}

double TargetBelief::ProbabilityInDisk(const Eigen::Vector2d& center, double r) const {
  double s = 0.0;
  const double r2 = r * r;
  for (const Particle& p : particles_) {
    if ((p.position - center).squaredNorm() <= r2) s += p.weight;
  }
  return s;
}

void TargetBelief::PredictTo(double t) {
  if (!(t >= time_) || !std::isfinite(t)) {
    throw std::invalid_argument("TargetBelief::PredictTo: time " + std::to_string(t) +
                                " is before the belief's " + std::to_string(time_));
  }
  const double tf = model_.intervals.back().end;
  const double until = std::min(t, tf);
  // Every particle is in the same interval, (t_j, t_{j+1}] as IntervalAt reads it.
  int j = model_.IntervalAt(time_);
  double from = time_;
  while (from < until) {
    const ManeuverInterval& in = model_.intervals[j];
    const double to = std::min(until, in.end);
    const double dt = to - from;
    if (!directions_current_) {
      directions_.resize(particles_.size());
      for (std::size_t k = 0; k < particles_.size(); ++k) {
        directions_[k] =
            Eigen::Vector2d(std::cos(particles_[k].heading), std::sin(particles_[k].heading));
      }
      directions_current_ = true;
    }
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      Particle& p = particles_[k];
      p.position += p.speed * dt * directions_[k];
    }
    from = to;
    if (from < until) {
      // Crossing t_{j+1}: the next interval's maneuver, drawn as SampleTrack draws it.
      ++j;
      const ManeuverInterval& next = model_.intervals[j];
      for (Particle& p : particles_) {
        p.heading = next.heading.Sample(rng_);
        p.speed = next.speed.Sample(rng_);
      }
      directions_current_ = false;
    }
  }
  time_ = t;
}

void TargetBelief::Update(std::span<const Look> looks, std::span<const double> others_silent) {
  if (!others_silent.empty() && others_silent.size() != looks.size()) {
    throw std::invalid_argument("TargetBelief::Update: others_silent needs one entry per look");
  }
  if (looks.empty()) return;
  std::vector<belief_detail::LookLikelihood> terms;
  terms.reserve(looks.size());
  for (std::size_t i = 0; i < looks.size(); ++i) {
    terms.emplace_back(looks[i], others_silent.empty() ? 1.0 : others_silent[i]);
  }
  // The posterior weights are computed aside: an impossible report must leave them as they were.
  // A look whose value outside its disk is exactly 1 (no report, no false alarms, no other
  // target) changes only the particles inside it: it visits the bins its disk overlaps, not
  // every particle. Each particle still takes its factors in look order, so the product is the
  // one a pass over every look gives, to the bit.
  const std::size_t n = particles_.size();
  likelihood_.assign(n, 1.0);
  double local_radius = 0.0;
  for (const belief_detail::LookLikelihood& term : terms) {
    if (term.OutsideValue() == 1.0) local_radius = std::max(local_radius, term.Radius());
  }
  if (local_radius > 0.0) BinParticles(local_radius);
  for (const belief_detail::LookLikelihood& term : terms) {
    if (term.OutsideValue() != 1.0 || !(local_radius > 0.0)) {
      for (std::size_t k = 0; k < n; ++k) likelihood_[k] *= term.At(particles_[k].position);
      continue;
    }
    // The bins of the disk's bounding box, widened so that rounding cannot drop an edge point.
    const double reach = term.Radius() * (1.0 + 1e-9) + 1e-9;
    const auto bin = [&](double x, double origin, int count) {
      // Clamped before the cast: a disk far wider than the cloud must not overflow an int.
      return static_cast<int>(std::clamp(std::floor((x - origin) / bin_cell_), 0.0, count - 1.0));
    };
    const Eigen::Vector2d& c = term.Center();
    if (c.x() + reach < bin_origin_.x() || c.y() + reach < bin_origin_.y() ||
        c.x() - reach > bin_origin_.x() + bins_x_ * bin_cell_ ||
        c.y() - reach > bin_origin_.y() + bins_y_ * bin_cell_) {
      continue;  // no particle can be inside
    }
    const double inside = term.InsideValue();
    const int bx0 = bin(c.x() - reach, bin_origin_.x(), bins_x_);
    const int bx1 = bin(c.x() + reach, bin_origin_.x(), bins_x_);
    const int by0 = bin(c.y() - reach, bin_origin_.y(), bins_y_);
    const int by1 = bin(c.y() + reach, bin_origin_.y(), bins_y_);
    for (int by = by0; by <= by1; ++by) {
      for (int b = by * bins_x_ + bx0; b <= by * bins_x_ + bx1; ++b) {
        for (int e = bin_start_[b]; e < bin_start_[b + 1]; ++e) {
          const int k = bin_particles_[e];
          if (term.Inside(particles_[k].position)) likelihood_[k] *= inside;
        }
      }
    }
  }
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    likelihood_[k] *= particles_[k].weight;
    total += likelihood_[k];
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    // No particle explains the report, so Bayes' rule is undefined on this sample: the belief
    // keeps the weights it had (the best the sample says) and counts the update.
    ++impossible_updates_;
    return;
  }
  const double inv = 1.0 / total;
  for (std::size_t k = 0; k < particles_.size(); ++k) particles_[k].weight = likelihood_[k] * inv;
  if (EffectiveSampleSize() < settings_.resample_threshold * settings_.particles) Resample();
}

void TargetBelief::Resample() {
  // Systematic resampling: N evenly spaced points (u0 + k) / N through the weights' CDF, one
  // uniform draw per resampling.
  const std::size_t n = particles_.size();
  const double step = 1.0 / static_cast<double>(n);
  double u = UniformOpen01(rng_) * step;
  scratch_.resize(n);
  double cdf = particles_[0].weight;
  std::size_t src = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (u > cdf && src + 1 < n) cdf += particles_[++src].weight;
    scratch_[k] = particles_[src];
    scratch_[k].weight = step;
    u += step;
  }
  particles_.swap(scratch_);
  directions_current_ = false;
  ++resamplings_;
  Regularise();
}

namespace {

// Copies of one particle share its heading and speed, and within an interval nothing parts
// them: a few detections in a row leave a handful of velocities, none the target's, and later
// looks find no particle where the target is (impossible updates: the belief is lost for the
// rest of the interval; docs/closed-loop.md, "The belief"). So after resampling each heading
// and speed moves by a Gaussian kernel of this many standard deviations of the resampled
// set's, reflected into the interval's support (regularised resampling). Positions stay:
// what the looks ruled out stays ruled out. Measured on paper_fig5's closed loop.
constexpr double kVelocityKernel = 0.6;

double Reflected(double x, const ScalarDistribution& support) {
  if (x < support.low) x = 2.0 * support.low - x;
  if (x > support.high) x = 2.0 * support.high - x;
  return std::clamp(x, support.low, support.high);
}

}  // namespace

void TargetBelief::Regularise() {
  const ManeuverInterval& in = model_.intervals[model_.IntervalAt(time_)];
  const double n = static_cast<double>(particles_.size());
  double heading_mean = 0.0, speed_mean = 0.0;
  for (const Particle& p : particles_) heading_mean += p.heading / n, speed_mean += p.speed / n;
  double heading_var = 0.0, speed_var = 0.0;
  for (const Particle& p : particles_) {
    heading_var += (p.heading - heading_mean) * (p.heading - heading_mean) / n;
    speed_var += (p.speed - speed_mean) * (p.speed - speed_mean) / n;
  }
  const double heading_kernel = kVelocityKernel * std::sqrt(heading_var);
  const double speed_kernel = kVelocityKernel * std::sqrt(speed_var);
  // Two draws per particle in particle order, whatever the kernels (fixed draws per step).
  for (Particle& p : particles_) {
    const double dh = heading_kernel * StandardNormal(rng_);
    const double dv = speed_kernel * StandardNormal(rng_);
    p.heading = Reflected(p.heading + dh, in.heading);
    p.speed = Reflected(p.speed + dv, in.speed);
  }
  directions_current_ = false;
}

void TargetBelief::BinParticles(double cell) {
  Eigen::Vector2d low = particles_.front().position, high = low;
  for (const Particle& p : particles_) {
    low = low.cwiseMin(p.position);
    high = high.cwiseMax(p.position);
  }
  // Bins at least a disk wide, and no more of them than about the particles (a spread-out
  // cloud gets wider bins rather than a sparse index).
  const Eigen::Vector2d extent = high - low;
  const double fewest_wide = std::sqrt(static_cast<double>(particles_.size()));
  bin_cell_ = std::max({cell, extent.x() / fewest_wide, extent.y() / fewest_wide});
  bin_origin_ = low;
  bins_x_ = static_cast<int>(extent.x() / bin_cell_) + 1;
  bins_y_ = static_cast<int>(extent.y() / bin_cell_) + 1;
  const auto bin_of = [&](const Eigen::Vector2d& x) {
    const int bx = std::min(static_cast<int>((x.x() - low.x()) / bin_cell_), bins_x_ - 1);
    const int by = std::min(static_cast<int>((x.y() - low.y()) / bin_cell_), bins_y_ - 1);
    return by * bins_x_ + bx;
  };
  bin_start_.assign(static_cast<std::size_t>(bins_x_) * bins_y_ + 1, 0);
  for (const Particle& p : particles_) ++bin_start_[bin_of(p.position) + 1];
  for (std::size_t b = 1; b < bin_start_.size(); ++b) bin_start_[b] += bin_start_[b - 1];
  bin_particles_.resize(particles_.size());
  std::vector<int>& fill = scratch_bin_fill_;
  fill.assign(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    bin_particles_[fill[bin_of(particles_[k].position)]++] = static_cast<int>(k);
  }
}

void UpdateBeliefs(std::span<TargetBelief> beliefs, std::span<const Look> looks) {
  for (const TargetBelief& b : beliefs) {
    if (b.Time() != beliefs.front().Time()) {
      throw std::invalid_argument("UpdateBeliefs: the beliefs are at different times");
    }
  }
  const std::size_t m_count = beliefs.size();
  const std::size_t n = looks.size();
  // silent[m][i] = 1 - pd_i q_{m,i}: the chance that target m does not make sensor i report,
  // from the predicted beliefs before any of them is updated.
  std::vector<std::vector<double>> silent(m_count, std::vector<double>(n, 1.0));
  if (m_count > 1) {
    for (std::size_t m = 0; m < m_count; ++m) {
      for (std::size_t i = 0; i < n; ++i) {
        silent[m][i] = 1.0 - looks[i].detection_probability *
                                 beliefs[m].ProbabilityInDisk(looks[i].position, looks[i].radius);
      }
    }
  }
  std::vector<double> others(n, 1.0);
  for (std::size_t m = 0; m < m_count; ++m) {
    for (std::size_t i = 0; i < n; ++i) {
      double p = 1.0;
      for (std::size_t o = 0; o < m_count; ++o) {
        if (o != m) p *= silent[o][i];
      }
      others[i] = p;
    }
    beliefs[m].Update(looks, others);
  }
}

}  // namespace trackcover::sim
