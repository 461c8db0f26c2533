#include "trackcover/planners/context.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "trackcover/sim/resources.hpp"

namespace trackcover::planners {

PlanningContext::PlanningContext(const sim::Scenario& scenario, int threads,
                                 PlanProgressSink progress)
    : scenario_(scenario), threads_(threads), progress_(std::move(progress)) {}

const std::vector<sim::CoverageModel>& PlanningContext::GroupCoverages() const {
  std::call_once(coverage_once_, [this] {
    for (int g = 0; g < static_cast<int>(scenario_.targets.size()); ++g) {
      coverage_.push_back(sim::CoverageModel::Build(scenario_, g));
    }
    coverage_built_.store(true, std::memory_order_release);
  });
  return coverage_;
}

const sim::CoverageModel& PlanningContext::Coverage() const {
  return GroupCoverages().front();
}

const sim::FastCoverage& PlanningContext::WorldStepCoverage() const {
  return UniformTimeCoverage(scenario_.NumSteps());
}

const sim::FastCoverage& PlanningContext::UniformTimeCoverage(int steps) const {
  const std::vector<sim::CoverageModel>& models = GroupCoverages();
  std::lock_guard lock(fast_mutex_);
  std::unique_ptr<sim::FastCoverage>& slot = fast_by_steps_[steps];
  if (!slot) {
    // Refused before anything is allocated, at the scenario key to change.
    sim::CheckMarginalTable(scenario_, steps, threads_);
    std::vector<double> times;
    times.reserve(steps);
    const double dt = (scenario_.tf - scenario_.t0) / steps;
    for (int k = 1; k <= steps; ++k) times.push_back(std::min(scenario_.tf, scenario_.t0 + k * dt));
    const std::vector<sim::TargetGroup>& groups = scenario_.targets;
    if (groups.size() == 1 && groups.front().count == 1) {
      slot = std::make_unique<sim::FastCoverage>(models.front(), std::move(times), threads_);
    } else {
      // Expected detections of several targets: the count-weighted sum of the groups' marginals.
      std::vector<sim::FastCoverage> parts;
      std::vector<double> counts;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        parts.emplace_back(models[g], times, threads_);
        counts.push_back(groups[g].count);
      }
      slot = std::make_unique<sim::FastCoverage>(sim::FastCoverage::Sum(parts, counts));
    }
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
  if (coverage_built_.load(std::memory_order_acquire)) {
    for (const sim::CoverageModel& model : coverage_) seconds += model.PrecomputeSeconds();
  }
  return seconds;
}

}  // namespace trackcover::planners
