#pragma once
// What planners of one scenario share: the scenario and the per-scenario belief precomputation
// (the coverage model and the time marginals at the world's steps), built once on first use.
// Const and thread-safe, so Monte-Carlo workers share one context.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/coverage_field.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::planners {

// Where a plan that takes a while has got to, after each of its iterations: what it is doing,
// its iterations so far, J of its latest iterate (on its own time grid) and that iterate's
// largest separation violation (m^2).
struct PlanProgress {
  const char* stage = "";
  int iterations = 0;
  double objective = 0.0;
  double violation = 0.0;
};
using PlanProgressSink = std::function<void(const PlanProgress&)>;

class PlanningContext {
 public:
  // `threads` is used only by the one-off precomputation (0: all cores). Planners that iterate
  // report to `progress` (when given) from the thread that plans; where one context serves
  // several planning threads (montecarlo), it is left empty.
  explicit PlanningContext(const sim::Scenario& scenario, int threads = 1,
                           PlanProgressSink progress = {});

  const sim::Scenario& scenario() const { return scenario_; }
  // The first target group's coverage model (heat maps of one target); GroupCoverages has one
  // per group (scenario.targets), all on the same grid.
  const sim::CoverageModel& Coverage() const;
  const std::vector<sim::CoverageModel>& GroupCoverages() const;
  // f_X(t_k) at the world's step times t_1 .. t_K (index k - 1). With several targets, the
  // count-weighted sum over the groups: P_d and J count expected detections.
  const sim::FastCoverage& WorldStepCoverage() const;
  // f_X at T0 + k (Tf - T0) / steps for k = 1 .. steps (index k - 1): planners' own time grids,
  // built once per distinct `steps` and shared.
  const sim::FastCoverage& UniformTimeCoverage(int steps) const;
  // P_d of radius r at UniformTimeCoverage(steps)'s times as a field over space
  // (sim::CoverageField): what the optimal-control planners evaluate, thousands of times per
  // plan. Built once per (steps, r) and shared; its build counts as precomputation. Refused
  // (sim::ScenarioError) when the fields built so far and this one would pass the memory limit.
  const sim::CoverageField& CoverageField(int steps, double r) const;
  // A planner's own per-scenario table (greedy's candidate columns, say), built by `build` on
  // the first call with `key` and shared by every planner and thread of this context after
  // that; the key must name everything the table depends on. Its build time counts as
  // precomputation.
  template <typename T>
  std::shared_ptr<const T> Shared(const std::string& key,
                                  const std::function<std::shared_ptr<const T>()>& build) const {
    return std::static_pointer_cast<const T>(
        SharedTable(key, [&]() -> std::shared_ptr<const void> { return build(); }));
  }
  // Time spent building everything above so far (0 if never asked for).
  double PrecomputeSeconds() const;
  int threads() const { return threads_; }
  // Reports to the progress sink, if there is one.
  void ReportProgress(const PlanProgress& progress) const {
    if (progress_) progress_(progress);
  }
  bool WantsProgress() const { return static_cast<bool>(progress_); }

 private:
  sim::Scenario scenario_;
  int threads_;
  PlanProgressSink progress_;
  mutable std::once_flag coverage_once_;
  mutable std::vector<sim::CoverageModel> coverage_;  // one per target group
  mutable std::atomic<bool> coverage_built_{false};
  mutable std::mutex fast_mutex_;
  mutable std::map<int, std::unique_ptr<sim::FastCoverage>> fast_by_steps_;
  struct SharedSlot {
    std::once_flag once;
    std::shared_ptr<const void> table;
  };
  std::shared_ptr<const void> SharedTable(
      const std::string& key, const std::function<std::shared_ptr<const void>()>& build) const;
  mutable std::mutex shared_mutex_;  // guards the map and the seconds, never held while building
  mutable std::map<std::string, std::shared_ptr<SharedSlot>> shared_;
  mutable double shared_seconds_ = 0.0;
  mutable std::mutex field_mutex_;    // guards field_bytes_ and field_work_
  mutable double field_bytes_ = 0.0;  // estimated bytes of the coverage fields built so far
  mutable double field_work_ = 0.0;   // ... and their multiply-adds
};

}  // namespace trackcover::planners
