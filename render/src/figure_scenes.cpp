#include "trackcover/render/figure_scenes.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "map_panel.hpp"

namespace trackcover::render {

namespace {

// Sizes scale with the panels' width (a panel is ~600 px at scale 1), so the text keeps its
// size relative to the plots however many panels there are.
float TrajectoriesScale(int width, int panels) {
  return static_cast<float>(width) / (600.0f * std::max(panels, 1));
}

struct TrajectoriesLayout {
  std::vector<Mapping> panels;
  Rect color_bar;
  Rect legend;
  float scale = 1.0f;
};

TrajectoriesLayout LayOutTrajectories(int count, const sim::Region& region, int width, int height,
                                      bool color_bar, const MapStyle& style,
                                      const LegendOptions& legend_options) {
  TrajectoriesLayout layout;
  const float s = TrajectoriesScale(width, count);
  layout.scale = s;
  const MapStyle st = style.Scaled(s);
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  const float legend_h = LegendHeight(st, legend_options);
  const float legend_w = std::min(w - 20 * s, 1100 * s);
  layout.legend = {(w - legend_w) / 2, h - 12 * s - legend_h, (w + legend_w) / 2, h - 12 * s};
  const float right = color_bar ? 120 * s : 16 * s;
  const float left = 84 * s;
  const float gap = 84 * s;
  const float top = 92 * s;
  const float bottom = layout.legend.y0 - 64 * s;
  const int n = std::max(count, 1);
  const float pw = (w - left - right - gap * (n - 1)) / n;
  for (int p = 0; p < n; ++p) {
    const float x0 = left + p * (pw + gap);
    layout.panels.push_back(Mapping::FitEqualAspect(region.x_min, region.x_max, region.y_min,
                                                    region.y_max, {x0, top, x0 + pw, bottom}));
  }
  const Rect last = layout.panels.back().pixels();
  layout.color_bar = {last.x1 + 28 * s, last.y0, last.x1 + 46 * s, last.y1};
  return layout;
}

}  // namespace

int SuggestedTrajectoriesHeight(int width, int panels, const sim::Region& region) {
  const int n = std::max(panels, 1);
  const double s = TrajectoriesScale(width, n);
  const double aspect = region.Height() / std::max(region.Width(), 1e-9);
  const double legend = 2 * 14 * 1.75 + 14 * 0.8;    // LegendHeight, two rows, at scale 1
  const double fixed_h = 92 + 64 + 12 + legend + 4;  // LayOutTrajectories' vertical margins
  const double fixed_w = 84 + 120 + 84.0 * (n - 1);  // and horizontal ones
  const int h = static_cast<int>(std::lround(s * fixed_h + aspect * (width - s * fixed_w) / n));
  return h + (h % 2);  // even, like every size the CLI makes
}

Scene BuildTrajectoriesFigure(const std::vector<FrameState>& panels, const std::string& title,
                              int width, int height, const MapStyle& style) {
  if (panels.empty()) throw std::invalid_argument("BuildTrajectoriesFigure: no panels");
  const bool any_density = std::any_of(panels.begin(), panels.end(), [](const FrameState& f) {
    return f.density && !f.density->Empty();
  });
  LegendOptions legend_options;
  legend_options.columns = 4;
  legend_options.planned_paths = false;
  for (const FrameState& f : panels) {
    for (const VehicleView& v : f.vehicles) {
      legend_options.planned_paths |= !v.planned.empty();
      legend_options.highlight |= v.highlighted;
    }
  }
  const TrajectoriesLayout layout =
      LayOutTrajectories(static_cast<int>(panels.size()), panels.front().region, width, height,
                         any_density, style, legend_options);
  const MapStyle st = style.Scaled(layout.scale);
  Scene scene;
  scene.width = width;
  scene.height = height;
  scene.background = st.page;
  scene.Add(
      Text{title, {width / 2.0f, 40 * layout.scale}, st.title_size, st.title, HAlign::kCenter});
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Mapping& m = layout.panels[p];
    // Each panel's colours are relative to its own maximum: the pdf spreads out over time.
    AppendMapContents(scene, panels[p], m, st);
    AppendAxes(scene, m, {"x [m]", p == 0 ? "y [m]" : ""}, st.axes);
    char label[64];
    std::snprintf(label, sizeof label, "t = %.1f s", panels[p].time);
    scene.Add(Text{label,
                   {(m.pixels().x0 + m.pixels().x1) / 2, m.pixels().y0 - 10 * layout.scale},
                   st.subtitle_size * 1.1f,
                   st.title,
                   HAlign::kCenter});
  }
  if (any_density) {
    AppendColorBar(scene, layout.color_bar, 1.0, "pdf / panel maximum", st.axes);
  }
  AppendLegend(scene, layout.legend, st, legend_options);
  return scene;
}

ControlHistory ControlHistoryOf(const sim::MissionRecord& record, int sensor) {
  ControlHistory h;
  h.sensor = sensor;
  for (const std::vector<Eigen::Vector2d>& step : record.controls) {
    if (sensor < 0 || sensor >= static_cast<int>(step.size())) {
      throw std::out_of_range("sensor " + std::to_string(sensor) + " is not in the record");
    }
    h.u.push_back(step[sensor]);
  }
  h.times.assign(record.times.begin(),
                 record.times.begin() + std::min(record.times.size(), h.u.size() + 1));
  return h;
}

std::vector<Mapping> ControlsFigureMappings(const ControlHistory& history, int width, int height) {
  const float s = height / 700.0f;
  const double t0 = history.times.empty() ? 0.0 : history.times.front();
  const double t1 = history.times.size() < 2 ? t0 + 1.0 : history.times.back();
  const float left = 96 * s;
  const float right = width - 24 * s;
  const float top = 76 * s;
  const float bottom = height - 60 * s;
  const float gap = 70 * s;
  const float ph = (bottom - top - gap) / 2;
  return {Mapping(t0, t1, -1.3, 1.3, {left, top, right, top + ph}),
          Mapping(t0, t1, -1.3, 1.3, {left, top + ph + gap, right, bottom})};
}

Scene BuildControlsFigure(const ControlHistory& history, const std::string& title, int width,
                          int height, const MapStyle& style) {
  const float s = height / 700.0f;
  const MapStyle st = style.Scaled(s);
  Scene scene;
  scene.width = width;
  scene.height = height;
  scene.background = st.page;
  scene.Add(Text{title, {width / 2.0f, 40 * s}, st.title_size, st.title, HAlign::kCenter});
  const std::vector<Mapping> maps = ControlsFigureMappings(history, width, height);
  const Rgba curve[2] = {Hex(0x4dd0e1), Hex(0xffb74d)};
  const Rgba bound = Hex(0xef5350, 0.9f);
  const char* names[2] = {"u_x", "u_y"};
  for (int axis = 0; axis < 2; ++axis) {
    const Mapping& m = maps[axis];
    scene.Add(Clip{true, m.pixels()});
    scene.Add(FilledRect{m.pixels(), Hex(0x1f2229)});
    const Point zero_a = m.ToPixel(m.world_x0(), 0.0);
    const Point zero_b = m.ToPixel(m.world_x1(), 0.0);
    scene.Add(Polyline{{zero_a, zero_b}, 1.0f * s, st.axes.frame.WithAlpha(0.5f)});
    for (double b : {-1.0, 1.0}) {
      scene.Add(Polyline{
          {m.ToPixel(m.world_x0(), b), m.ToPixel(m.world_x1(), b)}, 1.6f * s, bound, 8 * s, 5 * s});
    }
    Polyline line{{}, 1.8f * s, curve[axis]};
    for (std::size_t k = 0; k < history.u.size() && k + 1 < history.times.size(); ++k) {
      const double u = axis == 0 ? history.u[k].x() : history.u[k].y();
      line.points.push_back(m.ToPixel(history.times[k], u));  // zero-order hold: a staircase
      line.points.push_back(m.ToPixel(history.times[k + 1], u));
    }
    if (line.points.size() > 1) scene.Add(std::move(line));
    scene.Add(Clip{false, {}});
    AppendAxes(scene, m, {axis == 1 ? "t [s]" : "", names[axis]}, st.axes);
    // Key above the plot's right end, clear of the curve and the bounds.
    const Rect& r = m.pixels();
    const float ky = r.y0 - 12 * s;
    const float kx = r.x1 - 250 * s;
    scene.Add(Polyline{{{kx, ky}, {kx + 28 * s, ky}}, 1.8f * s, curve[axis]});
    scene.Add(Text{std::string(names[axis]) + "(t)",
                   {kx + 36 * s, ky},
                   st.legend_size,
                   st.axes.text,
                   HAlign::kLeft,
                   VAlign::kMiddle});
    scene.Add(Polyline{{{kx + 110 * s, ky}, {kx + 138 * s, ky}}, 1.6f * s, bound, 8 * s, 5 * s});
    scene.Add(
        Text{"bounds \xc2\xb1"
             "1",
             {kx + 146 * s, ky},
             st.legend_size,
             st.axes.text,
             HAlign::kLeft,
             VAlign::kMiddle});
  }
  return scene;
}

}  // namespace trackcover::render
