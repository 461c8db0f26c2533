#include "trackcover/planners/context.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "trackcover/sim/resources.hpp"

namespace trackcover::planners {

PlanningContext::PlanningContext(const sim::Scenario& scenario, int threads,
                                 PlanProgressSink progress)
    : scenario_(scenario), threads_(threads), progress_(std::move(progress)) {}

const sim::CoverageModel& PlanningContext::Coverage() const {
  std::call_once(coverage_once_, [this] {
    coverage_ = std::make_unique<sim::CoverageModel>(sim::CoverageModel::Build(scenario_));
    coverage_built_.store(true, std::memory_order_release);
  });
  return *coverage_;
}

const sim::FastCoverage& PlanningContext::WorldStepCoverage() const {
  return UniformTimeCoverage(scenario_.NumSteps());
}

const sim::FastCoverage& PlanningContext::UniformTimeCoverage(int steps) const {
  const sim::CoverageModel& model = Coverage();
  std::lock_guard lock(fast_mutex_);
  std::unique_ptr<sim::FastCoverage>& slot = fast_by_steps_[steps];
  if (!slot) {
    // Refused before anything is allocated, at the scenario key to change.
    sim::CheckMarginalTable(scenario_, steps, threads_);
    std::vector<double> times;
    times.reserve(steps);
    const double dt = (scenario_.tf - scenario_.t0) / steps;
    for (int k = 1; k <= steps; ++k) times.push_back(std::min(scenario_.tf, scenario_.t0 + k * dt));
    slot = std::make_unique<sim::FastCoverage>(model, std::move(times), threads_);
  }
  return *slot;
}

const sim::CoverageField& PlanningContext::CoverageField(int steps, double r) const {
  const sim::FastCoverage& coverage = UniformTimeCoverage(steps);
  // The radius's exact bits name it: sensors of one radius share a field.
  std::string key = "coverage_field:" + std::to_string(steps) + ":";
  key.append(reinterpret_cast<const char*>(&r), sizeof r);
  return *Shared<sim::CoverageField>(key, [&] {
    // One field per radius: a scenario of many radii adds them all up.
    const double bytes = sim::CoverageField::EstimateBytes(coverage, r);
    const double work = sim::CoverageField::EstimateWork(coverage, r);
    {
      std::lock_guard lock(field_mutex_);
      sim::CheckCoverageField(scenario_, steps, field_bytes_ + bytes, field_work_ + work);
      field_bytes_ += bytes;
      field_work_ += work;
    }
    return std::make_shared<const sim::CoverageField>(coverage, r, threads_);
  });
}

std::shared_ptr<const void> PlanningContext::SharedTable(
    const std::string& key, const std::function<std::shared_ptr<const void>()>& build) const {
  std::shared_ptr<SharedSlot> slot;
  {
    std::lock_guard lock(shared_mutex_);
    std::shared_ptr<SharedSlot>& entry = shared_[key];
    if (!entry) entry = std::make_shared<SharedSlot>();
    slot = entry;
  }
  // Other keys build concurrently; callers of this key wait for the one build.
  std::call_once(slot->once, [&] {
    const auto start = std::chrono::steady_clock::now();
    slot->table = build();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(shared_mutex_);
    shared_seconds_ += seconds;
  });
  return slot->table;
}

double PlanningContext::PrecomputeSeconds() const {
  double seconds = 0.0;
  {
    std::lock_guard lock(shared_mutex_);
    seconds += shared_seconds_;
  }
  {
    std::lock_guard lock(fast_mutex_);
    for (const auto& [steps, fast] : fast_by_steps_) seconds += fast->PrecomputeSeconds();
  }
  if (coverage_built_.load(std::memory_order_acquire)) seconds += coverage_->PrecomputeSeconds();
  return seconds;
}

}  // namespace trackcover::planners
