#pragma once
// One video frame: title, the region map (heat map, target, vehicles, events), its axes, the
// colour scale and a legend. Pure: tests check pixels against FrameLayout without GL.
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/map_style.hpp"
#include "trackcover/render/scene.hpp"

namespace trackcover::render {

struct FrameLayout {
  Mapping map;     // the region, equal aspect
  Rect color_bar;  // empty when the frame has no density
  Rect legend;
  Point title;         // baseline start of the title
  float scale = 1.0f;  // style sizes are multiplied by this
};

FrameLayout ComputeFrameLayout(int width, int height, const sim::Region& region);

// `style` is given at 720 pixels high; it is scaled to `height`.
Scene BuildFrameScene(const FrameState& state, int width, int height, const MapStyle& style = {});

}  // namespace trackcover::render
