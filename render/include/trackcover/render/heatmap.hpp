#pragma once
// The pdf heat map's source: the coverage library's time-marginal density of the target
// position X(t) (sim/coverage.hpp), adapted to render's own DensityGrid.
#include <optional>

#include "trackcover/render/density_grid.hpp"
#include "trackcover/sim/belief.hpp"
#include "trackcover/sim/coverage.hpp"

namespace trackcover::render {

// Node-centred coverage grid -> cell-centred render grid: node (ix, iy) becomes the cell
// centred on it, so the box of stored nodes maps one to one onto raster texels.
DensityGrid ToRenderGrid(const sim::DensityGrid& density);

class Heatmap {
 public:
  // The model is cheap to copy (shared data): take the planning context's, built once.
  explicit Heatmap(sim::CoverageModel model) : model_(std::move(model)) {}
  // f_X(t); nothing when the density is empty (all its mass has left the grid).
  std::optional<DensityGrid> At(double t) const;

 private:
  sim::CoverageModel model_;
};

}  // namespace trackcover::render
