#pragma once
// Time-marginal densities f_X(t): f_Xj convolved with interval j's displacement over
// tau = t - t_j, on the belief grid. FastCoverage builds hundreds, so a builder keeps its
// buffers from one time to the next (one builder per thread).
#include "coverage/box.hpp"
#include "coverage/impl.hpp"

namespace trackcover::sim::coverage_detail {

// Mass (per unit total) below which a marginal's border rows and columns are dropped.
inline constexpr double kMarginalTrimMass = 1e-8;

class MarginalBuilder {
 public:
  explicit MarginalBuilder(const CoverageModel::Impl& model) : model_(model) {}

  // f_X(t): the values inside the returned rectangle of Values() (the grid, trimmed to the
  // box of non-negligible mass); valid until the next call. Zero outside the rectangle.
  Rect Compute(double t);
  const Box<double>& Values() const { return *values_; }

 private:
  const CoverageModel::Impl& model_;
  Box<double> kernel64_;
  Box<float> kernel_;
  Box<float> conv_;
  Box<double> coef_;
  Box<double> mid_;
  Box<double> fine_;
  Box<double> conv_values_;
  const Box<double>* values_ = &fine_;
};

// What FastCoverage stores: f (the part of `values` inside `r`) sharpened for the disk edge
// (coverage_disk.hpp), magnitudes below flush_relative of the largest set to zero, as float.
// The box is r grown by one node per side.
Box<float> SharpenedForDisk(const Box<double>& values, const Rect& r, double flush_relative);

}  // namespace trackcover::sim::coverage_detail
