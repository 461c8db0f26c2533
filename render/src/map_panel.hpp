#pragma once
// The region map shared by frames and figures: heat map, trails, paths, FoVs, vehicles,
// target and events drawn into one mapping; and the legend that explains them.
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/map_style.hpp"
#include "trackcover/render/scene.hpp"

namespace trackcover::render {

// Heat map pixels for `grid` over `mapping`, colours scaled so `max_value` is the top.
Raster DensityRaster(const DensityGrid& grid, const Mapping& mapping, double max_value);

// Everything inside the region, clipped to the mapping's rectangle (axes not included).
void AppendMapContents(Scene& scene, const FrameState& state, const Mapping& mapping,
                       const MapStyle& style);

struct LegendOptions {
  bool planned_paths = true;
  bool highlight = false;  // the "sensor of controls.png" entry
  bool false_alarms = false;
  bool beliefs = false;
  int columns = 1;
};

// The legend's height for `options` at `style`, so callers can lay it out.
float LegendHeight(const MapStyle& style, const LegendOptions& options);
void AppendLegend(Scene& scene, Rect area, const MapStyle& style, const LegendOptions& options);

}  // namespace trackcover::render
