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

// Per step k = 1 .. K: the fraction of `first_report`'s targets reported by t_k.
std::vector<double> ReportedBy(const std::vector<std::uint64_t>& first_report, int num_steps) {
  std::vector<double> fraction(num_steps, 0.0);
  if (first_report.empty()) return fraction;
  std::vector<std::uint64_t> at(num_steps + 1, 0);
  for (std::uint64_t k : first_report) {
    if (k > static_cast<std::uint64_t>(num_steps)) throw std::invalid_argument("Summarise: step");
    ++at[k];
  }
  std::uint64_t reported = 0;
  for (int k = 1; k <= num_steps; ++k) {
    reported += at[k];
    fraction[k - 1] = static_cast<double>(reported) / static_cast<double>(first_report.size());
  }
  return fraction;
}

}  // namespace

ReportSummary SummariseReports(const std::vector<const DetectionRecord*>& records, int num_steps) {
  ReportSummary summary;
  std::vector<std::vector<double>> reported;
  std::vector<double> by_tf;
  std::vector<std::uint64_t> report_steps;  // every reported target's first step
  std::uint64_t targets = 0, flights = 0, false_detections = 0, keeping_targets = 0;
  double keeping = 0.0;
  for (const DetectionRecord* r : records) {
    if (r->kept_steps.size() != r->first_report.size()) {
      throw std::invalid_argument("Summarise: detection lists differ in length");
    }
    reported.push_back(ReportedBy(r->first_report, num_steps));
    by_tf.push_back(reported.back().empty() ? 0.0 : reported.back().back());
    targets += r->first_report.size();
    flights += r->flights;
    false_detections += r->false_detections;
    for (std::size_t j = 0; j < r->first_report.size(); ++j) {
      const std::uint64_t first = r->first_report[j];
      if (first == 0) continue;
      report_steps.push_back(first);
      const std::uint64_t after = static_cast<std::uint64_t>(num_steps) - first;
      if (after == 0) continue;  // reported at Tf: no step left to keep it
      keeping += static_cast<double>(r->kept_steps[j]) / static_cast<double>(after);
      ++keeping_targets;
    }
  }
  summary.reported = BandOf(reported, num_steps);
  summary.detected_by_tf = StatOf(by_tf);
  // The median with undetected targets as never: the ceil(n/2)-th earliest report.
  const std::uint64_t half = (targets + 1) / 2;
  if (targets > 0 && report_steps.size() >= half) {
    std::nth_element(report_steps.begin(), report_steps.begin() + (half - 1), report_steps.end());
    summary.first_report_median_step = static_cast<int>(report_steps[half - 1]);
  }
  if (keeping_targets > 0) summary.track_keeping_mean = keeping / keeping_targets;
  summary.false_detections_mean =
      flights > 0 ? static_cast<double>(false_detections) / static_cast<double>(flights) : 0.0;
  return summary;
}

std::vector<PlannerSummary> Summarise(const MonteCarloSpec& spec, int num_steps,
                                      const std::vector<ConditionOutcome>& outcomes) {
  std::vector<PlannerSummary> summaries;
  for (std::size_t p = 0; p < spec.planners.size(); ++p) {
    std::vector<std::vector<double>> analytic, instant, detection, overcount;
    std::vector<double> objective, instant_avg, detection_final, overcount_avg;
    std::vector<const DetectionRecord*> reports;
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
      reports.push_back(&o.detections);
      instant.push_back(Fractions(o.counts.inside, spec.Tracks()));
      detection.push_back(Fractions(o.counts.detected, spec.Tracks()));
      overcount.push_back(Fractions(o.counts.excess, spec.Tracks()));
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
    summary.reports = SummariseReports(reports, num_steps);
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
