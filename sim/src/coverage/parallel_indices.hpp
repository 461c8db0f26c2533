#pragma once
// Runs independent jobs 0..count-1 on `threads` workers (0: all cores). Workers take the next
// index from a shared counter, so results written per index do not depend on the thread count.
// make_worker() is called once per worker thread and returns its job, callable with an index
// (per-worker scratch lives in it). A worker's failure (bad_alloc) stops the rest and is
// rethrown here.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace trackcover::sim::coverage_detail {

template <typename MakeWorker>
void ForEachIndexInParallel(int count, int threads, const MakeWorker& make_worker) {
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::clamp(workers, 1, std::max(count, 1));
  std::atomic<int> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto run = [&] {
    try {
      auto job = make_worker();
      for (int k = next++; k < count; k = next++) job(k);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  if (workers == 1) {
    run();
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(run);
    for (std::thread& th : pool) th.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace trackcover::sim::coverage_detail
