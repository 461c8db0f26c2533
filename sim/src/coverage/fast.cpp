// FastCoverage: time marginals f_X(t_k) precomputed once (float, trimmed boxes), P_d as their
// integral over each disk with a smooth edge (coverage_disk.hpp).
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "coverage/disk.hpp"
#include "coverage/fast_data.hpp"
#include "coverage/impl.hpp"
#include "coverage/marginal.hpp"
#include "coverage/parallel_indices.hpp"
#include "coverage/stencil.hpp"

namespace trackcover::sim {

namespace {

// Stored marginal values below this fraction of the largest are zero (float keeps ~1e-7).
constexpr double kNegligibleMarginal = 1e-12;

}  // namespace

FastCoverage::FastCoverage(const CoverageModel& model, std::vector<double> times, int threads) {
  const auto start = std::chrono::steady_clock::now();
  auto data = std::make_shared<Data>();
  const CoverageModel::Impl& impl = *model.impl_;
  data->grid = impl.grid;
  for (double t : times) coverage_detail::LocateTime(impl.target, t);  // validates every time
  data->times = std::move(times);
  const int k_count = static_cast<int>(data->times.size());
  data->marginals.resize(k_count);
  coverage_detail::ForEachIndexInParallel(k_count, threads, [&] {
    return [&, builder = coverage_detail::MarginalBuilder(impl)](int k) mutable {
      const coverage_detail::Rect r = builder.Compute(data->times[k]);
      data->marginals[k] =
          coverage_detail::SharpenedForDisk(builder.Values(), r, kNegligibleMarginal);
    };
  });
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  data_ = std::move(data);
}

int FastCoverage::NumTimes() const {
  return static_cast<int>(data_->times.size());
}
const std::vector<double>& FastCoverage::Times() const {
  return data_->times;
}
double FastCoverage::PrecomputeSeconds() const {
  return data_->precompute_seconds;
}

namespace {

// One disk: the radius's stencils when it has them, else the direct sum with the same edge.
struct DiskMethod {
  const coverage_detail::DiskStencils* stencils = nullptr;
  std::optional<coverage_detail::EdgeProfile> edge;
};

DiskMethod MethodFor(const FastCoverage::Data& data, double r) {
  DiskMethod m;
  m.stencils = data.StencilsFor(r);
  if (!m.stencils) m.edge.emplace(r, data.grid.cell);
  return m;
}

double DiskPd(const coverage_detail::Box<float>& f, const GridGeometry& grid,
              const Eigen::Vector2d& s, double r, const DiskMethod& method, Eigen::Vector2d* grad) {
  if (!(r > 0.0) || !s.allFinite() || f.Empty()) {
    if (grad) grad->setZero();
    return 0.0;
  }
  const double p = method.stencils
                       ? method.stencils->Integral(f, grid, s, grad)
                       : coverage_detail::SmoothDiskIntegral(f, grid, s, *method.edge, grad);
  // A probability: the marginal is stored sharpened (f - (h^2/8) lap f, slightly negative
  // just outside its mass) and in float, so a disk that sees only that fringe sums to ~-1e-10
  // and one that holds all of it may pass 1 by float rounding. Only the value is clamped: the
  // gradient stays the integral's, which the planners follow (it is ~0 wherever this acts).
  return std::clamp(p, 0.0, 1.0);
}

}  // namespace

double FastCoverage::Pd(int k, const Eigen::Vector2d& s, double r, Eigen::Vector2d* grad) const {
  const coverage_detail::Box<float>& f = data_->marginals.at(k);
  return DiskPd(f, data_->grid, s, r, MethodFor(*data_, r), grad);
}

double FastCoverage::Objective(const NetworkPositions& positions, const std::vector<double>& radii,
                               NetworkPositions* grad, std::vector<double>* per_time) const {
  const std::size_t k_count = data_->times.size();
  if (positions.size() != k_count) {
    throw std::invalid_argument("FastCoverage::Objective: positions must have one row per time");
  }
  const double inv_k = k_count == 0 ? 0.0 : 1.0 / static_cast<double>(k_count);
  // One disk method per sensor, not per evaluation.
  std::vector<DiskMethod> methods;
  methods.reserve(radii.size());
  for (double r : radii) methods.push_back(MethodFor(*data_, r));
  if (grad) grad->resize(k_count);
  if (per_time) per_time->assign(k_count, 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < k_count; ++k) {
    const std::vector<Eigen::Vector2d>& row = positions[k];
    if (row.size() != radii.size()) {
      throw std::invalid_argument(
          "FastCoverage::Objective: each row needs one position per radius");
    }
    if (k + 1 < k_count && positions[k + 1].size() == radii.size()) {
      const coverage_detail::Box<float>& next = data_->marginals[k + 1];
      for (std::size_t i = 0; i < radii.size(); ++i) {
        if (positions[k + 1][i].allFinite() && radii[i] > 0.0) {
          coverage_detail::PrefetchDisk(next, data_->grid, positions[k + 1][i], radii[i]);
        }
      }
    }
    if (grad) (*grad)[k].resize(row.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < row.size(); ++i) {
      Eigen::Vector2d g;
      sum += DiskPd(data_->marginals[k], data_->grid, row[i], radii[i], methods[i],
                    grad ? &g : nullptr);
      if (grad) (*grad)[k][i] = inv_k * g;
    }
    if (per_time) (*per_time)[k] = sum;
    total += sum;
  }
  return inv_k * total;
}

DensityGrid FastCoverage::Density(int k) const {
  const coverage_detail::Box<float>& f = data_->marginals.at(k);
  DensityGrid d;
  d.grid = data_->grid;
  d.ix0 = f.ix0;
  d.iy0 = f.iy0;
  d.nx = f.nx;
  d.ny = f.ny;
  d.values.assign(f.v.begin(), f.v.end());
  return d;
}

std::size_t FastCoverage::MemoryBytes() const {
  std::size_t bytes = sizeof(Data) + data_->times.capacity() * sizeof(double);
  for (const auto& m : data_->marginals) bytes += sizeof(m) + m.v.capacity() * sizeof(float);
  return bytes;
}

}  // namespace trackcover::sim
