// FastCoverage: time marginals f_X(t_k) precomputed once (float, trimmed boxes), P_d as their
// integral over each disk with a smooth edge (coverage_disk.hpp).
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "coverage/belief_build.hpp"
#include "coverage/disk.hpp"
#include "coverage/fast_data.hpp"
#include "coverage/impl.hpp"
#include "coverage/marginal.hpp"
#include "coverage/parallel_indices.hpp"
#include "coverage/stencil.hpp"

namespace trackcover::sim {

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
      data->marginals[k] = coverage_detail::SharpenedForDisk(builder.Values(), r,
                                                             coverage_detail::kNegligibleMarginal);
    };
  });
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  data_ = std::move(data);
}

namespace {

bool SameGrid(const GridGeometry& a, const GridGeometry& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.cell == b.cell && a.nx == b.nx && a.ny == b.ny;
}

}  // namespace

FastCoverage FastCoverage::FromDensities(const GridGeometry& grid, std::vector<double> times,
                                         std::vector<DensityGrid> densities, double pd_bound,
                                         int threads) {
  const auto start = std::chrono::steady_clock::now();
  if (densities.size() != times.size()) {
    throw std::invalid_argument("FastCoverage::FromDensities: one density per time is needed");
  }
  if (!(pd_bound > 0.0) || !std::isfinite(pd_bound)) {
    throw std::invalid_argument("FastCoverage::FromDensities: pd_bound must be positive");
  }
  for (const DensityGrid& d : densities) {
    if (!SameGrid(d.grid, grid) ||
        d.values.size() != static_cast<std::size_t>(d.nx) * static_cast<std::size_t>(d.ny)) {
      throw std::invalid_argument("FastCoverage::FromDensities: a density is on another grid");
    }
  }
  auto data = std::make_shared<Data>();
  data->grid = grid;
  data->times = std::move(times);
  data->pd_bound = pd_bound;
  const int k_count = static_cast<int>(data->times.size());
  data->marginals.resize(k_count);
  coverage_detail::ForEachIndexInParallel(k_count, threads, [&] {
    return [&](int k) {
      const coverage_detail::Box<double> box = coverage_detail::ToBox(densities[k]);
      const coverage_detail::Rect r =
          coverage_detail::TrimmedRect(box, coverage_detail::GridRect(grid),
                                       coverage_detail::kMarginalTrimMass / grid.CellArea());
      data->marginals[k] =
          coverage_detail::SharpenedForDisk(box, r, coverage_detail::kNegligibleMarginal);
    };
  });
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return FastCoverage(std::move(data));
}

FastCoverage FastCoverage::Sum(const std::vector<FastCoverage>& parts,
                               const std::vector<double>& weights) {
  if (parts.empty() || parts.size() != weights.size()) {
    throw std::invalid_argument("FastCoverage::Sum: one weight per part, at least one part");
  }
  const auto start = std::chrono::steady_clock::now();
  const Data& first = *parts.front().data_;
  auto data = std::make_shared<Data>();
  data->grid = first.grid;
  data->times = first.times;
  data->pd_bound = 0.0;
  for (std::size_t g = 0; g < parts.size(); ++g) {
    const Data& p = *parts[g].data_;
    if (p.times != first.times || !SameGrid(p.grid, first.grid)) {
      throw std::invalid_argument("FastCoverage::Sum: the parts need the same grid and times");
    }
    if (!(weights[g] >= 0.0) || !std::isfinite(weights[g])) {
      throw std::invalid_argument("FastCoverage::Sum: weights must be finite and non-negative");
    }
    data->pd_bound += weights[g] * p.pd_bound;
  }
  const std::size_t k_count = first.times.size();
  data->marginals.resize(k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    // The union of the parts' boxes, summed in double and stored as float again.
    coverage_detail::Rect u{0, 0, 0, 0};
    bool any = false;
    for (const FastCoverage& part : parts) {
      const coverage_detail::Box<float>& b = part.data_->marginals[k];
      if (b.Empty()) continue;
      const coverage_detail::Rect e = coverage_detail::Extent(b);
      u = any ? coverage_detail::Rect{std::min(u.x0, e.x0), std::min(u.y0, e.y0),
                                      std::max(u.x1, e.x1), std::max(u.y1, e.y1)}
              : e;
      any = true;
    }
    if (!any) continue;
    coverage_detail::Box<double> sum =
        coverage_detail::Box<double>::Zeros(u.x0, u.y0, u.x1 - u.x0, u.y1 - u.y0);
    for (std::size_t g = 0; g < parts.size(); ++g) {
      const coverage_detail::Box<float>& b = parts[g].data_->marginals[k];
      for (int iy = b.iy0; iy < b.iy0 + b.ny; ++iy) {
        const float* src = b.Row(iy);
        double* dst = sum.Row(iy) + (b.ix0 - u.x0);
        for (int c = 0; c < b.nx; ++c) dst[c] += weights[g] * static_cast<double>(src[c]);
      }
    }
    coverage_detail::CastInto(sum, &data->marginals[k]);
  }
  // The parts' precomputation is part of the sum's.
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const FastCoverage& part : parts) data->precompute_seconds += part.PrecomputeSeconds();
  return FastCoverage(std::move(data));
}

double FastCoverage::PdBound() const {
  return data_->pd_bound;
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

double DiskPd(const FastCoverage::Data& data, const coverage_detail::Box<float>& f,
              const Eigen::Vector2d& s, double r, const DiskMethod& method, Eigen::Vector2d* grad) {
  const GridGeometry& grid = data.grid;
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
  return std::clamp(p, 0.0, data.pd_bound);
}

}  // namespace

double FastCoverage::Pd(int k, const Eigen::Vector2d& s, double r, Eigen::Vector2d* grad) const {
  const coverage_detail::Box<float>& f = data_->marginals.at(k);
  return DiskPd(*data_, f, s, r, MethodFor(*data_, r), grad);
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
      sum += DiskPd(*data_, data_->marginals[k], row[i], radii[i], methods[i], grad ? &g : nullptr);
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
