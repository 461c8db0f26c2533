#pragma once
// FastCoverage's shared data, visible to the other fast-path evaluators of sim (CoverageField
// tabulates P_d from the same marginals and stencils).
#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "coverage/box.hpp"
#include "coverage/stencil.hpp"
#include "trackcover/sim/coverage.hpp"

namespace trackcover::sim {

struct FastCoverage::Data {
  GridGeometry grid;
  std::vector<double> times;
  std::vector<coverage_detail::Box<float>> marginals;
  double pd_bound = 1.0;  // the marginals' total mass can reach this (targets summed)
  double precompute_seconds = 0.0;

  // Disk stencils by radius, built on first use: logically const (a cache) and shared by
  // copies and threads. Entries are only ever appended and never change once published, so
  // readers scan the published slots without a lock; builders serialise on a mutex.
  static constexpr int kMaxStencilRadii = 16;
  mutable std::mutex stencil_mutex;
  mutable std::vector<std::unique_ptr<const coverage_detail::DiskStencils>> stencil_owner;
  mutable std::array<std::atomic<const coverage_detail::DiskStencils*>, kMaxStencilRadii>
      stencil_slots{};
  mutable std::atomic<int> stencil_count{0};

  // nullptr when the radius is better served by the direct disk sum (or too many radii).
  const coverage_detail::DiskStencils* StencilsFor(double r) const {
    if (!coverage_detail::DiskStencils::Worthwhile(r, grid.cell)) return nullptr;
    const int n = stencil_count.load(std::memory_order_acquire);
    for (int i = 0; i < n; ++i) {
      const coverage_detail::DiskStencils* s = stencil_slots[i].load(std::memory_order_acquire);
      if (s->Radius() == r) return s;
    }
    const std::lock_guard<std::mutex> lock(stencil_mutex);
    const int m = stencil_count.load(std::memory_order_relaxed);
    for (int i = 0; i < m; ++i) {
      const coverage_detail::DiskStencils* s = stencil_slots[i].load(std::memory_order_relaxed);
      if (s->Radius() == r) return s;  // another thread built it meanwhile
    }
    if (m == kMaxStencilRadii) return nullptr;
    stencil_owner.push_back(std::make_unique<const coverage_detail::DiskStencils>(r, grid.cell));
    stencil_slots[m].store(stencil_owner.back().get(), std::memory_order_release);
    stencil_count.store(m + 1, std::memory_order_release);
    return stencil_owner.back().get();
  }
};

namespace coverage_detail {

// For sim's builders of marginals other than the prior's (a belief's predictive): they fill a
// Data and wrap it.
struct FastCoverageAccess {
  static FastCoverage Make(std::shared_ptr<const FastCoverage::Data> data) {
    return FastCoverage(std::move(data));
  }
};

// Stored marginal values below this fraction of the largest are zero (float keeps ~1e-7).
inline constexpr double kNegligibleMarginal = 1e-12;

}  // namespace coverage_detail
}  // namespace trackcover::sim
