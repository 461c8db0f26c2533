#pragma once
// P_d of one radius as a field over space, tabulated once per time: FastCoverage::Pd at every
// belief-grid node, interpolated between nodes by a C1 bicubic (Catmull-Rom) patch. For planners
// that evaluate P_d at n K points per iteration thousands of times: one look-up reads 16 nodes
// instead of integrating the marginal over the disk (docs/coverage.md, "Coverage fields").
//
// At the nodes the field is FastCoverage::Pd (to float rounding); between them it differs by the
// interpolation error, measured in docs/coverage.md and bounded in tests/coverage. The gradient
// is the exact derivative of the value returned, and it is continuous (FastCoverage's steps by
// ~1% across its 1/16-cell lattice). Const, thread-safe and cheap to copy (shared data).
#include <Eigen/Core>
#include <cstddef>
#include <memory>

#include "trackcover/sim/coverage.hpp"

namespace trackcover::sim {

class CoverageField {
 public:
  // Tabulates P_d for radius r > 0 at every time of `coverage` on `threads` workers (0: all
  // cores); the result does not depend on the thread count.
  CoverageField(const FastCoverage& coverage, double r, int threads = 1);

  double Radius() const;
  int NumTimes() const;
  // P_d at coverage.Times()[k] for a sensor at s; grad (if given) gets dP_d/ds. A non-finite s
  // gives 0.
  double Pd(int k, const Eigen::Vector2d& s, Eigen::Vector2d* grad = nullptr) const;
  // Asks for the cache lines Pd(k, s) will read (the tables of a long horizon exceed the
  // caches; callers that know their next look-ups ask a few ahead). No effect on results.
  void Prefetch(int k, const Eigen::Vector2d& s) const;

  std::size_t MemoryBytes() const;  // the node tables (float, one trimmed box per time)
  double PrecomputeSeconds() const;

  // An upper bound on MemoryBytes for `coverage` and r, before building (resource checks).
  static double EstimateBytes(const FastCoverage& coverage, double r);
  // The multiply-adds of building it, for the same checks (limits::kMaxCoverageWork).
  static double EstimateWork(const FastCoverage& coverage, double r);

  struct Data;

 private:
  std::shared_ptr<const Data> data_;
};

}  // namespace trackcover::sim
