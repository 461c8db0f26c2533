#include "optimal_control/work_split.hpp"

#include <algorithm>
#include <stdexcept>

namespace trackcover::planners {

WorkSplit::WorkSplit(int parts) : parts_(std::max(1, parts)), errors_(parts_) {
  for (int part = 1; part < parts_; ++part) helpers_.emplace_back([this, part] { Help(part); });
}

WorkSplit::~WorkSplit() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& helper : helpers_) helper.join();
}

void WorkSplit::Help(int part) {
  long seen = 0;
  for (;;) {
    const std::function<void(int)>* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    std::exception_ptr error;
    try {
      (*job)(part);
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      errors_[part] = error;
      if (--running_ == 0) done_.notify_one();
    }
  }
}

void WorkSplit::Run(const std::function<void(int part)>& job) {
  std::fill(errors_.begin(), errors_.end(), nullptr);
  if (parts_ > 1) {
    const std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    running_ = parts_ - 1;
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr own;
  try {
    job(0);
  } catch (...) {
    own = std::current_exception();
  }
  if (parts_ > 1) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return running_ == 0; });
    job_ = nullptr;
  }
  if (own) std::rethrow_exception(own);
  for (const std::exception_ptr& error : errors_) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace trackcover::planners
