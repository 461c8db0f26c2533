#pragma once
// Worker threads over Monte-Carlo conditions. Each worker takes the next condition from a
// shared counter and evaluates it alone (EvaluateCondition shares only const data),
// so a condition's result never depends on the thread count; results arrive in finish order
// and the caller journals them.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "trackcover/eval/montecarlo.hpp"

namespace trackcover::eval {

class ConditionPool {
 public:
  // The arguments must outlive the pool.
  ConditionPool(const planners::PlanningContext& context, const planners::PlannerRegistry& registry,
                const MonteCarloSpec& spec, std::vector<int> conditions, int threads);
  ~ConditionPool();  // stops taking conditions and joins (an unfinished one is abandoned)
  ConditionPool(const ConditionPool&) = delete;
  ConditionPool& operator=(const ConditionPool&) = delete;

  // The next finished condition, waiting at most `timeout`; nullopt on timeout or once every
  // condition was delivered (see Exhausted). Rethrows a worker's exception.
  std::optional<ConditionOutcome> Next(std::chrono::milliseconds timeout);
  bool Exhausted();

 private:
  void Work();

  const planners::PlanningContext& context_;
  const planners::PlannerRegistry& registry_;
  const MonteCarloSpec& spec_;
  const std::vector<int> conditions_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<ConditionOutcome> finished_;
  std::size_t next_ = 0;       // next index into conditions_ to start
  std::size_t delivered_ = 0;  // outcomes handed to the caller
  bool stop_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace trackcover::eval
