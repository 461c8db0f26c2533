#include "trackcover/eval/condition_pool.hpp"

#include <algorithm>

namespace trackcover::eval {

ConditionPool::ConditionPool(const planners::PlanningContext& context,
                             const planners::PlannerRegistry& registry, const MonteCarloSpec& spec,
                             std::vector<int> conditions, int threads)
    : context_(context), registry_(registry), spec_(spec), conditions_(std::move(conditions)) {
  const int workers = std::clamp(threads, 1, std::max(1, static_cast<int>(conditions_.size())));
  for (int w = 0; w < workers; ++w) workers_.emplace_back([this] { Work(); });
}

ConditionPool::~ConditionPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  for (std::thread& worker : workers_) worker.join();
}

void ConditionPool::Work() {
  for (;;) {
    int condition = 0;
    {
      std::lock_guard lock(mutex_);
      if (stop_ || next_ >= conditions_.size()) return;
      condition = conditions_[next_++];
    }
    try {
      ConditionOutcome outcome = EvaluateCondition(context_, registry_, spec_, condition);
      std::lock_guard lock(mutex_);
      finished_.push_back(std::move(outcome));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
    }
    ready_.notify_all();
  }
}

std::optional<ConditionOutcome> ConditionPool::Next(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] {
    return error_ || !finished_.empty() || delivered_ == conditions_.size();
  });
  if (error_) std::rethrow_exception(error_);
  if (finished_.empty()) return std::nullopt;
  ConditionOutcome outcome = std::move(finished_.front());
  finished_.pop_front();
  ++delivered_;
  return outcome;
}

bool ConditionPool::Exhausted() {
  std::lock_guard lock(mutex_);
  return delivered_ == conditions_.size();
}

}  // namespace trackcover::eval
