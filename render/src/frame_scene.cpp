#include "trackcover/render/frame_scene.hpp"

#include <algorithm>
#include <cstdio>

#include "map_panel.hpp"

namespace trackcover::render {

FrameLayout ComputeFrameLayout(int width, int height, const sim::Region& region) {
  FrameLayout layout;
  const float s = height / 720.0f;
  layout.scale = s;
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  // Room for the y tick labels on the left, the x labels below, the scale and legend right.
  const Rect area{84 * s, 80 * s, std::max(w - 310 * s, 100 * s), h - 64 * s};
  Mapping fitted =
      Mapping::FitEqualAspect(region.x_min, region.x_max, region.y_min, region.y_max, area);
  // Left-aligned, so the spare width goes to the right panel rather than a gap.
  Rect px = fitted.pixels();
  const float shift = px.x0 - area.x0;
  px.x0 -= shift;
  px.x1 -= shift;
  layout.map = Mapping(region.x_min, region.x_max, region.y_min, region.y_max, px);
  const float panel_x = px.x1 + 34 * s;
  layout.color_bar = {panel_x, px.y0, panel_x + 18 * s, px.y0 + px.Height() * 0.42f};
  layout.legend = {panel_x, layout.color_bar.y1 + 30 * s, std::min(panel_x + 250 * s, w - 8 * s),
                   0.0f};
  layout.title = {12 * s, 34 * s};
  return layout;
}

Scene BuildFrameScene(const FrameState& state, int width, int height, const MapStyle& style) {
  const FrameLayout layout = ComputeFrameLayout(width, height, state.region);
  const MapStyle st = style.Scaled(layout.scale);
  Scene scene;
  scene.width = width;
  scene.height = height;
  scene.background = st.page;

  char title[256];
  std::snprintf(title, sizeof title, "%s  \xc2\xb7  planner %s  \xc2\xb7  t = %.2f s",
                state.scenario.c_str(), state.planner.c_str(), state.time);
  scene.Add(Text{title, layout.title, st.title_size, st.title});
  char false_alarms[64] = "";
  if (state.false_alarm) {
    std::snprintf(false_alarms, sizeof false_alarms, ", false alarms: %zu",
                  state.false_alarms.size());
  }
  char subtitle[320];
  std::snprintf(subtitle, sizeof subtitle,
                "%zu sensors  \xc2\xb7  step %d  \xc2\xb7  detection events so far: %d%s%s",
                state.vehicles.size(), state.step, state.detections_so_far, false_alarms,
                state.beliefs   ? "  \xc2\xb7  belief from every look"
                : state.density ? ""
                                : "  \xc2\xb7  (no pdf)");
  scene.Add(Text{subtitle,
                 {layout.title.x, layout.title.y + st.subtitle_size * 1.6f},
                 st.subtitle_size,
                 st.subtitle});

  AppendMapContents(scene, state, layout.map, st);
  AppendAxes(scene, layout.map, {"x [m]", "y [m]"}, st.axes);

  Rect legend = layout.legend;
  if (state.density && !state.density->Empty()) {
    AppendColorBar(scene, layout.color_bar, state.density->Max(),
                   "target pdf p(x, t) [1/m\xc2\xb2]", st.axes);
  } else {
    legend.y0 = layout.color_bar.y0;  // no scale: the legend moves up
  }
  LegendOptions options;
  options.planned_paths = std::any_of(state.vehicles.begin(), state.vehicles.end(),
                                      [](const VehicleView& v) { return !v.planned.empty(); });
  options.false_alarms = state.false_alarm;
  options.beliefs = state.beliefs;
  legend.y1 = legend.y0 + LegendHeight(st, options);
  AppendLegend(scene, legend, st, options);
  return scene;
}

}  // namespace trackcover::render
