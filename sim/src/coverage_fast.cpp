// FastCoverage: time marginals f_X(t_k) precomputed once (float, trimmed boxes), P_d as their
// integral over each disk with a one-cell linear edge.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "coverage_disk.hpp"
#include "coverage_impl.hpp"

namespace trackcover::sim {

struct FastCoverage::Data {
  GridGeometry grid;
  std::vector<double> times;
  std::vector<coverage_detail::Box<float>> marginals;
  double precompute_seconds = 0.0;
};

namespace {

coverage_detail::Box<float> ToFloat(const coverage_detail::Box<double>& b) {
  coverage_detail::Box<float> f;
  f.ix0 = b.ix0;
  f.iy0 = b.iy0;
  f.nx = b.nx;
  f.ny = b.ny;
  f.v.assign(b.v.begin(), b.v.end());
  return f;
}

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
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::clamp(workers, 1, std::max(k_count, 1));
  // Each time is independent; workers take the next index from a shared counter.
  std::atomic<int> next{0};
  auto work = [&] {
    for (int k = next++; k < k_count; k = next++) {
      data->marginals[k] = ToFloat(
          coverage_detail::SharpenForRampDisk(coverage_detail::ComputeMarginal(impl, data->times[k])));
    }
  };
  if (workers == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work);
    for (std::thread& th : pool) th.join();
  }
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  data_ = std::move(data);
}

int FastCoverage::NumTimes() const { return static_cast<int>(data_->times.size()); }
const std::vector<double>& FastCoverage::Times() const { return data_->times; }
double FastCoverage::PrecomputeSeconds() const { return data_->precompute_seconds; }

double FastCoverage::Pd(int k, const Eigen::Vector2d& s, double r, Eigen::Vector2d* grad) const {
  const coverage_detail::Box<float>& f = data_->marginals.at(k);
  if (!(r > 0.0) || !s.allFinite() || f.Empty()) {
    if (grad) grad->setZero();
    return 0.0;
  }
  return coverage_detail::RampDiskIntegral(f, data_->grid, s, r, grad);
}

double FastCoverage::Objective(const NetworkPositions& positions, const std::vector<double>& radii,
                               NetworkPositions* grad, std::vector<double>* per_time) const {
  const std::size_t k_count = data_->times.size();
  if (positions.size() != k_count) {
    throw std::invalid_argument("FastCoverage::Objective: positions must have one row per time");
  }
  const double inv_k = k_count == 0 ? 0.0 : 1.0 / static_cast<double>(k_count);
  if (grad) grad->resize(k_count);
  if (per_time) per_time->assign(k_count, 0.0);
  double total = 0.0;
  for (std::size_t k = 0; k < k_count; ++k) {
    const std::vector<Eigen::Vector2d>& row = positions[k];
    if (row.size() != radii.size()) {
      throw std::invalid_argument("FastCoverage::Objective: each row needs one position per radius");
    }
    if (grad) (*grad)[k].resize(row.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < row.size(); ++i) {
      Eigen::Vector2d g;
      sum += Pd(static_cast<int>(k), row[i], radii[i], grad ? &g : nullptr);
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
