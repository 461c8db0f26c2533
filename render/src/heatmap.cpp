#include "trackcover/render/heatmap.hpp"

namespace trackcover::render {

DensityGrid ToRenderGrid(const sim::DensityGrid& density) {
  DensityGrid out;
  const sim::GridGeometry& g = density.grid;
  out.cell = g.cell;
  out.x0 = g.x0 + (density.ix0 - 0.5) * g.cell;
  out.y0 = g.y0 + (density.iy0 - 0.5) * g.cell;
  out.nx = density.nx;
  out.ny = density.ny;
  out.values.reserve(density.values.size());
  // Interpolation can leave tiny negative lobes; a density is drawn as >= 0.
  for (double v : density.values) out.values.push_back(v > 0 ? static_cast<float>(v) : 0.0f);
  return out;
}

std::optional<DensityGrid> Heatmap::At(double t) const {
  const sim::DensityGrid density = model_.MarginalDensity(t);
  if (density.nx <= 0 || density.ny <= 0 || density.values.empty()) return std::nullopt;
  return ToRenderGrid(density);
}

}  // namespace trackcover::render
