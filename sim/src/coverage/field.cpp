// CoverageField: FastCoverage's P_d at the grid nodes, one trimmed box per time, and a
// Catmull-Rom patch between them.
#include "trackcover/sim/coverage_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "coverage/box.hpp"
#include "coverage/disk.hpp"
#include "coverage/fast_data.hpp"
#include "coverage/parallel_indices.hpp"
#include "coverage/stencil.hpp"

namespace trackcover::sim {

struct CoverageField::Data {
  double radius = 0.0;
  GridGeometry grid;
  std::vector<coverage_detail::Box<float>> nodes;  // P at node (x0 + ix h, y0 + iy h)
  double precompute_seconds = 0.0;
};

namespace {

// Nodes beyond a marginal's box where a disk of radius r can still reach its mass: the stencil
// reach, or the direct sum's r plus the edge half-width (coverage_disk.hpp), plus one.
// A double, for the estimates: a huge radius overflows an int (NodeTable runs only once the
// estimate has passed the memory limit).
double NodeReach(double r, double cell) {
  return std::ceil(r / cell + 0.5 * (1.0 + std::sqrt(2.0))) + 1.0;
}

coverage_detail::Box<float> NodeTable(const FastCoverage::Data& fast,
                                      const coverage_detail::Box<float>& f, double r) {
  coverage_detail::Box<float> out;
  if (f.Empty()) return out;
  if (const coverage_detail::DiskStencils* stencils = fast.StencilsFor(r)) {
    stencils->NodeValues(f, fast.grid, &out);
    return out;
  }
  // Wide disks: the direct sum at each node.
  const int reach = static_cast<int>(NodeReach(r, fast.grid.cell));
  out.Reset(f.ix0 - reach, f.iy0 - reach, f.nx + 2 * reach, f.ny + 2 * reach);
  const coverage_detail::EdgeProfile edge(r, fast.grid.cell);
  for (int iy = out.iy0; iy < out.iy0 + out.ny; ++iy) {
    float* row = out.Row(iy);
    for (int ix = out.ix0; ix < out.ix0 + out.nx; ++ix) {
      const Eigen::Vector2d s(fast.grid.x0 + ix * fast.grid.cell,
                              fast.grid.y0 + iy * fast.grid.cell);
      row[ix - out.ix0] =
          static_cast<float>(coverage_detail::SmoothDiskIntegral(f, fast.grid, s, edge, nullptr));
    }
  }
  return out;
}

// Catmull-Rom weights of the four nodes around t in [0, 1) and their derivatives in t.
struct CubicWeights {
  double w[4];
  double d[4];
  explicit CubicWeights(double t) {
    const double t2 = t * t;
    const double t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
    w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
    w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
    w[3] = 0.5 * (t3 - t2);
    d[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
    d[1] = 0.5 * (9.0 * t2 - 10.0 * t);
    d[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
    d[3] = 0.5 * (3.0 * t2 - 2.0 * t);
  }
};

}  // namespace

CoverageField::CoverageField(const FastCoverage& coverage, double r, int threads) {
  if (!(r > 0.0) || !std::isfinite(r)) {
    throw std::invalid_argument("CoverageField: the radius must be positive and finite");
  }
  const auto start = std::chrono::steady_clock::now();
  const FastCoverage::Data& fast = *coverage.data_;
  // The tables' int extents (CheckCoverageField refuses such a field by its memory long before).
  if (!(NodeReach(r, fast.grid.cell) <= 1e8)) {
    throw std::invalid_argument(
        "CoverageField: the radius spans more grid cells than a table holds");
  }
  auto data = std::make_shared<Data>();
  data->radius = r;
  data->grid = fast.grid;
  const int k_count = static_cast<int>(fast.marginals.size());
  data->nodes.resize(k_count);
  // Times are independent, so the tables do not depend on the thread count.
  coverage_detail::ForEachIndexInParallel(k_count, threads, [&] {
    return [&](int k) { data->nodes[k] = NodeTable(fast, fast.marginals[k], r); };
  });
  data->precompute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  data_ = std::move(data);
}

double CoverageField::Radius() const {
  return data_->radius;
}
int CoverageField::NumTimes() const {
  return static_cast<int>(data_->nodes.size());
}
double CoverageField::PrecomputeSeconds() const {
  return data_->precompute_seconds;
}

std::size_t CoverageField::MemoryBytes() const {
  std::size_t bytes = sizeof(Data);
  for (const auto& b : data_->nodes) bytes += sizeof(b) + b.v.capacity() * sizeof(float);
  return bytes;
}

double CoverageField::EstimateBytes(const FastCoverage& coverage, double r) {
  const FastCoverage::Data& fast = *coverage.data_;
  const double pad = 2.0 * NodeReach(r, fast.grid.cell);
  double bytes = sizeof(Data);
  for (const auto& f : fast.marginals) {
    bytes += sizeof(f) + (f.nx + pad) * (f.ny + pad) * static_cast<double>(sizeof(float));
  }
  return bytes;
}

double CoverageField::EstimateWork(const FastCoverage& coverage, double r) {
  const FastCoverage::Data& fast = *coverage.data_;
  // Each cell of the marginal meets each tap of the stencil (NodeValues), or each node of a
  // table sums the cells of its disk (the direct sum, whose edge cells cost ~8 times as much
  // per cell, as measured): about pi (r / h + edge + 1)^2 either way.
  const double reach = r / fast.grid.cell + 0.5 * (1.0 + std::sqrt(2.0)) + 1.0;
  const double per_cell = coverage_detail::DiskStencils::Worthwhile(r, fast.grid.cell) ? 1.0 : 8.0;
  const double pad = 2.0 * NodeReach(r, fast.grid.cell);
  double work = 0.0;
  for (const auto& f : fast.marginals) {
    if (!f.Empty()) work += (f.nx + pad) * (f.ny + pad);
  }
  return work * per_cell * std::numbers::pi * reach * reach;
}

void CoverageField::Prefetch(int k, const Eigen::Vector2d& s) const {
  const coverage_detail::Box<float>& p = data_->nodes[k];
  const GridGeometry& g = data_->grid;
  const double u = (s.x() - g.x0) / g.cell;
  const double v = (s.y() - g.y0) / g.cell;
  if (!(u > p.ix0 && u < p.ix0 + p.nx - 3.0 && v > p.iy0 && v < p.iy0 + p.ny - 3.0)) return;
  const int ix = coverage_detail::FloorToInt(u);
  const int iy = coverage_detail::FloorToInt(v);
  for (int b = 0; b < 4; ++b) {
    const float* row = p.Row(iy - 1 + b) + (ix - 1 - p.ix0);
    __builtin_prefetch(row);
    __builtin_prefetch(row + 3);
  }
}

double CoverageField::Pd(int k, const Eigen::Vector2d& s, Eigen::Vector2d* grad) const {
  const coverage_detail::Box<float>& p = data_->nodes.at(k);
  if (grad) grad->setZero();
  if (p.Empty() || !s.allFinite()) return 0.0;
  const GridGeometry& g = data_->grid;
  const double inv_h = 1.0 / g.cell;
  const double u = (s.x() - g.x0) * inv_h;
  const double v = (s.y() - g.y0) * inv_h;
  // Outside the box widened by the patch's reach every node read is zero (and the int casts
  // below stay in range).
  if (!(u > p.ix0 - 2.0 && u < p.ix0 + p.nx + 1.0 && v > p.iy0 - 2.0 && v < p.iy0 + p.ny + 1.0)) {
    return 0.0;
  }
  const int ix = coverage_detail::FloorToInt(u);
  const int iy = coverage_detail::FloorToInt(v);
  const CubicWeights wx(u - ix);
  const CubicWeights wy(v - iy);
  const bool inside =
      ix - 1 >= p.ix0 && ix + 2 < p.ix0 + p.nx && iy - 1 >= p.iy0 && iy + 2 < p.iy0 + p.ny;
  double value = 0.0, gx = 0.0, gy = 0.0;
  for (int b = 0; b < 4; ++b) {
    double row_value = 0.0, row_slope = 0.0;
    if (inside) {
      const float* row = p.Row(iy - 1 + b) + (ix - 1 - p.ix0);
      for (int a = 0; a < 4; ++a) {
        row_value += wx.w[a] * row[a];
        row_slope += wx.d[a] * row[a];
      }
    } else {
      for (int a = 0; a < 4; ++a) {
        const double node = p.At(ix - 1 + a, iy - 1 + b);
        row_value += wx.w[a] * node;
        row_slope += wx.d[a] * node;
      }
    }
    value += wy.w[b] * row_value;
    gx += wy.w[b] * row_slope;
    gy += wy.d[b] * row_value;
  }
  if (grad) *grad = Eigen::Vector2d(gx * inv_h, gy * inv_h);
  return value;
}

}  // namespace trackcover::sim
