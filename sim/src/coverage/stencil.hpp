#pragma once
// The fast path's disk weights tabulated once per radius: a cell's weight depends only on its
// offset from the sensor, so stencils are stored for centre offsets on a 1/16-cell lattice
// within a cell and blended bilinearly. A disk integral is then four short dot products (no
// per-cell geometry). P is continuous and exactly bilinear in s inside each 1/16-cell square,
// so its gradient is exactly that of the value there; between squares the gradient steps by
// ~2% (a C1 blend needs nine tables and costs as much as the direct sum of coverage_disk.hpp).
// The weights are that file's smooth edge evaluated with the true distance.
#include <Eigen/Core>
#include <vector>

#include "coverage/box.hpp"
#include "trackcover/sim/belief.hpp"

namespace trackcover::sim::coverage_detail {

inline constexpr int kStencilSub = 16;  // tabulated centre offsets per cell and axis

class DiskStencils {
 public:
  DiskStencils(double r, double cell);

  double Radius() const { return radius_; }
  // Tables cost (2R+1)^2 (kStencilSub+1)^2 floats: worth it only for modest radii.
  static bool Worthwhile(double r, double cell);

  // P and dP/ds for density f on the grid `g` whose cell the stencils were built for.
  double Integral(const Box<float>& f, const GridGeometry& g, const Eigen::Vector2d& s,
                  Eigen::Vector2d* grad) const;
  // P at every grid node where it can be non-zero (the sensor exactly on a node, the table at
  // offset 0), as one correlation of f with that table: out spans f's box widened by the reach.
  void NodeValues(const Box<float>& f, const GridGeometry& g, Box<float>* out) const;

 private:
  std::size_t TableOffset(int i, int j) const {
    return (static_cast<std::size_t>(j) * (kStencilSub + 1) + i) * width_ * width_;
  }
  double radius_;
  int reach_;  // stencils cover cells within `reach_` of the centre's cell
  int width_;
  std::vector<int> first_;  // per stencil row: first column with a weight in any table
  std::vector<int> last_;
  std::vector<float> weights_;
};

}  // namespace trackcover::sim::coverage_detail
