#pragma once
// One job split into a fixed number of parts that run at once: part 0 on the calling thread,
// the others on helper threads started once and kept, so a split costs a wake-up, not a thread
// start (an evaluation at n = 1000 is split three times, a thousand times per plan). Which
// part does what is the job's business; the split only runs them and waits for all.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace trackcover::planners {

class WorkSplit {
 public:
  explicit WorkSplit(int parts);
  ~WorkSplit();
  WorkSplit(const WorkSplit&) = delete;
  WorkSplit& operator=(const WorkSplit&) = delete;

  int Parts() const { return parts_; }
  // Calls job(part) for part = 0 .. Parts() - 1 and returns once every part has returned;
  // rethrows the exception of the lowest part that threw. One Run at a time.
  void Run(const std::function<void(int part)>& job);

 private:
  void Help(int part);

  int parts_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;  // one per Run: helpers start a part when it moves
  int running_ = 0;      // helpers still in the current job
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
  std::vector<std::thread> helpers_;
};

}  // namespace trackcover::planners
