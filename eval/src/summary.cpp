// Mean, SD and overall figures over the N conditions, always summed in condition order.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "trackcover/eval/montecarlo.hpp"

namespace trackcover::eval {
namespace {

// Two passes (mean, then squared deviations) for accuracy; sample SD with N - 1.
Stat StatOf(const std::vector<double>& values) {
  Stat stat;
  if (values.empty()) return stat;
  double sum = 0.0;
  for (double v : values) sum += v;
  stat.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - stat.mean) * (v - stat.mean);
    stat.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return stat;
}

double TimeAverage(const std::vector<double>& series) {
  double sum = 0.0;
  for (double v : series) sum += v;
  return series.empty() ? 0.0 : sum / static_cast<double>(series.size());
}

// series[c][k] -> per-step band over c.
Band BandOf(const std::vector<std::vector<double>>& series, int num_steps) {
  Band band;
  band.mean.resize(num_steps);
  band.sd.resize(num_steps);
  std::vector<double> column(series.size());
  for (int k = 0; k < num_steps; ++k) {
    for (std::size_t c = 0; c < series.size(); ++c) column[c] = series[c][k];
    const Stat stat = StatOf(column);
    band.mean[k] = stat.mean;
    band.sd[k] = stat.sd;
  }
  return band;
}

std::vector<double> Fractions(const std::vector<std::uint64_t>& counts, int num_targets) {
  std::vector<double> out(counts.size());
  for (std::size_t k = 0; k < counts.size(); ++k) {
    out[k] = static_cast<double>(counts[k]) / static_cast<double>(num_targets);
  }
  return out;
}

}  // namespace

std::vector<PlannerSummary> Summarise(const MonteCarloSpec& spec, int num_steps,
                                      const std::vector<ConditionOutcome>& outcomes) {
  std::vector<PlannerSummary> summaries;
  for (std::size_t p = 0; p < spec.planners.size(); ++p) {
    std::vector<std::vector<double>> analytic, instant, detection, overcount;
    std::vector<double> objective, instant_avg, detection_final, overcount_avg;
    PlannerSummary summary;
    summary.planner = spec.planners[p];
    for (const ConditionOutcome& condition : outcomes) {
      if (condition.planners.size() != spec.planners.size() ||
          condition.planners[p].planner != spec.planners[p]) {
        throw std::invalid_argument("Summarise: condition " + std::to_string(condition.condition) +
                                    " does not hold the spec's planners");
      }
      const PlannerOutcome& o = condition.planners[p];
      if (static_cast<int>(o.pd_sum.size()) != num_steps ||
          static_cast<int>(o.counts.inside.size()) != num_steps) {
        throw std::invalid_argument("Summarise: wrong number of steps");
      }
      analytic.push_back(o.pd_sum);
      instant.push_back(Fractions(o.counts.inside, spec.num_targets));
      detection.push_back(Fractions(o.counts.detected, spec.num_targets));
      overcount.push_back(Fractions(o.counts.excess, spec.num_targets));
      objective.push_back(o.objective);
      instant_avg.push_back(TimeAverage(instant.back()));
      detection_final.push_back(detection.back().empty() ? 0.0 : detection.back().back());
      overcount_avg.push_back(TimeAverage(overcount.back()));
      if (o.max_separation_violation > 0.0) ++summary.overlap_conditions;
      summary.max_separation_violation =
          std::max(summary.max_separation_violation, o.max_separation_violation);
      summary.plan_seconds_mean += o.plan_seconds;
      summary.fly_seconds_mean += o.fly_seconds;
      summary.metric_seconds_mean += o.metric_seconds;
    }
    summary.analytic = BandOf(analytic, num_steps);
    summary.instant = BandOf(instant, num_steps);
    summary.track_detection = BandOf(detection, num_steps);
    summary.overcount = BandOf(overcount, num_steps);
    summary.objective = StatOf(objective);
    summary.instant_average = StatOf(instant_avg);
    summary.track_detection_final = StatOf(detection_final);
    summary.overcount_average = StatOf(overcount_avg);
    if (!outcomes.empty()) {
      const double n = static_cast<double>(outcomes.size());
      summary.plan_seconds_mean /= n;
      summary.fly_seconds_mean /= n;
      summary.metric_seconds_mean /= n;
    }
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

}  // namespace trackcover::eval
