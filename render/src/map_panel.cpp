#include "map_panel.hpp"

#include <algorithm>
#include <string>

namespace trackcover::render {

namespace {

std::vector<Point> ToPixels(const Mapping& m, const std::vector<Eigen::Vector2d>& world) {
  std::vector<Point> out;
  out.reserve(world.size());
  for (const Eigen::Vector2d& p : world) out.push_back(m.ToPixel(p.x(), p.y()));
  return out;
}

Point ToPixel(const Mapping& m, const Eigen::Vector2d& p) {
  return m.ToPixel(p.x(), p.y());
}

}  // namespace

MapStyle MapStyle::Scaled(float factor) const {
  MapStyle s = *this;
  for (float* v :
       {&s.vehicle_radius, &s.fov_min_radius, &s.fov_outline_width, &s.trail_width,
        &s.planned_width, &s.planned_dash, &s.planned_gap, &s.target_size, &s.target_track_width,
        &s.event_size, &s.particle_size, &s.highlight_width, &s.title_size, &s.subtitle_size,
        &s.legend_size, &s.axes.font_size, &s.axes.tick_length, &s.axes.line_width}) {
    *v *= factor;
  }
  return s;
}

Raster DensityRaster(const DensityGrid& grid, const Mapping& mapping, double max_value) {
  Raster r;
  const Point top_left = mapping.ToPixel(grid.x0, grid.y0 + grid.ny * grid.cell);
  const Point bottom_right = mapping.ToPixel(grid.x0 + grid.nx * grid.cell, grid.y0);
  r.rect = {top_left.x, top_left.y, bottom_right.x, bottom_right.y};
  r.width = grid.nx;
  r.height = grid.ny;
  r.rgba.resize(static_cast<std::size_t>(grid.nx) * grid.ny * 4);
  const double inv = max_value > 0 ? 1.0 / max_value : 0.0;
  std::uint8_t* out = r.rgba.data();
  for (int row = 0; row < grid.ny; ++row) {
    const float* in = grid.values.data() + static_cast<std::size_t>(grid.ny - 1 - row) * grid.nx;
    for (int i = 0; i < grid.nx; ++i) {
      const Rgba c = HeatColor(in[i] * inv);
      *out++ = ToByte(c.r);
      *out++ = ToByte(c.g);
      *out++ = ToByte(c.b);
      *out++ = 255;
    }
  }
  return r;
}

void AppendMapContents(Scene& scene, const FrameState& state, const Mapping& mapping,
                       const MapStyle& style) {
  const Rect& plot = mapping.pixels();
  scene.Add(Clip{true, plot});
  scene.Add(FilledRect{plot, style.region});
  if (state.density && !state.density->Empty()) {
    scene.Add(DensityRaster(*state.density, mapping, state.density->Max()));
  }
  // The beliefs under everything else: a particle's opacity grows with its weight, so the
  // mass the looks have ruled out fades and a detection's survivors stand out.
  for (const ParticleView& p : state.particles) {
    if (!(p.weight > 0.0f)) continue;
    const float alpha = std::clamp(0.2f + 0.45f * p.weight, 0.2f, 0.95f);
    scene.Add(Marker{ToPixel(mapping, p.position), style.particle_size, MarkerShape::kCircle,
                     style.particle.WithAlpha(alpha * style.particle.a)});
  }
  for (const VehicleView& v : state.vehicles) {
    if (v.planned.size() > 1) {
      scene.Add(Polyline{ToPixels(mapping, v.planned), style.planned_width, style.planned,
                         style.planned_dash, style.planned_gap});
    }
  }
  for (const VehicleView& v : state.vehicles) {
    if (v.trail.size() > 1) {
      scene.Add(Polyline{ToPixels(mapping, v.trail), style.trail_width, style.trail});
    }
  }
  for (const TargetView& t : state.targets) {
    if (t.track.size() > 1) {
      scene.Add(Polyline{ToPixels(mapping, t.track), style.target_track_width, style.target_track});
    }
  }
  for (const VehicleView& v : state.vehicles) {
    const float r =
        std::max(static_cast<float>(v.fov_radius) * mapping.ScaleX(), style.fov_min_radius);
    scene.Add(Disk{ToPixel(mapping, v.position), r,
                   v.detecting ? style.fov_detecting_fill : style.fov_fill,
                   v.detecting ? style.fov_detecting_outline : style.fov_outline,
                   style.fov_outline_width * (v.detecting ? 1.6f : 1.0f)});
  }
  for (const Eigen::Vector2d& p : state.contacts) {
    scene.Add(Marker{ToPixel(mapping, p),
                     style.event_size,
                     MarkerShape::kCross,
                     style.contact,
                     {},
                     style.event_size * 0.22f});
  }
  for (const Eigen::Vector2d& p : state.detections) {
    scene.Add(Marker{ToPixel(mapping, p), style.event_size, MarkerShape::kDiamond, style.detection,
                     style.target_outline, 1.0f});
  }
  for (const Eigen::Vector2d& p : state.false_alarms) {
    scene.Add(Marker{ToPixel(mapping, p), style.event_size, MarkerShape::kTriangle,
                     style.false_alarm, style.target_outline, 1.0f});
  }
  for (const VehicleView& v : state.vehicles) {
    scene.Add(Disk{ToPixel(mapping, v.position), style.vehicle_radius, style.vehicle});
    if (v.highlighted) {
      const float r =
          std::max(static_cast<float>(v.fov_radius) * mapping.ScaleX(), style.fov_min_radius);
      scene.Add(Disk{ToPixel(mapping, v.position),
                     r + style.highlight_width * 2.5f,
                     {0, 0, 0, 0},
                     style.highlight,
                     style.highlight_width});
    }
  }
  for (const TargetView& t : state.targets) {
    scene.Add(Marker{ToPixel(mapping, t.position), style.target_size, MarkerShape::kStar,
                     style.target, style.target_outline, 1.2f});
  }
  scene.Add(Clip{false, {}});
}

namespace {

struct LegendEntry {
  int kind;
  const char* label;
};

constexpr LegendEntry kEntries[] = {
    {0, "sensor and FoV"},
    {1, "FoV while detecting"},
    {2, "sensor trail"},
    {3, "planned path"},
    {4, "target (sampled)"},
    {5, "target track"},
    {6, "detection"},
    {7, "contact"},
    {8, "sensor of controls.png"},
    {9, "false alarm"},
    {10, "belief particles"},
};

std::vector<LegendEntry> EntriesFor(const LegendOptions& options) {
  std::vector<LegendEntry> out;
  for (const LegendEntry& e : kEntries) {
    if (e.kind == 3 && !options.planned_paths) continue;
    if (e.kind == 8 && !options.highlight) continue;
    if (e.kind == 9 && !options.false_alarms) continue;
    if (e.kind == 10 && !options.beliefs) continue;
    out.push_back(e);
  }
  return out;
}

void AppendSymbol(Scene& scene, int kind, Point c, float w, const MapStyle& s) {
  const float r = s.legend_size * 0.55f;
  switch (kind) {
    case 0:
      scene.Add(Disk{c, r, s.fov_fill, s.fov_outline, s.fov_outline_width});
      scene.Add(Disk{c, s.vehicle_radius, s.vehicle});
      break;
    case 1:
      scene.Add(
          Disk{c, r, s.fov_detecting_fill, s.fov_detecting_outline, s.fov_outline_width * 1.6f});
      break;
    case 2:
      scene.Add(Polyline{{{c.x - w / 2, c.y}, {c.x + w / 2, c.y}}, s.trail_width, s.trail});
      break;
    case 3:
      scene.Add(Polyline{{{c.x - w / 2, c.y}, {c.x + w / 2, c.y}},
                         s.planned_width,
                         s.planned,
                         s.planned_dash,
                         s.planned_gap});
      break;
    case 4:
      scene.Add(Marker{c, s.target_size, MarkerShape::kStar, s.target, s.target_outline, 1.2f});
      break;
    case 5:
      scene.Add(
          Polyline{{{c.x - w / 2, c.y}, {c.x + w / 2, c.y}}, s.target_track_width, s.target_track});
      break;
    case 6:
      scene.Add(
          Marker{c, s.event_size, MarkerShape::kDiamond, s.detection, s.target_outline, 1.0f});
      break;
    case 7:
      scene.Add(Marker{c, s.event_size, MarkerShape::kCross, s.contact, {}, s.event_size * 0.22f});
      break;
    case 9:
      scene.Add(
          Marker{c, s.event_size, MarkerShape::kTriangle, s.false_alarm, s.target_outline, 1.0f});
      break;
    case 10:
      for (int d = -1; d <= 1; ++d) {
        scene.Add(Marker{{c.x + d * s.particle_size * 2.2f, c.y + (d == 0 ? -1.5f : 1.5f)},
                         s.particle_size,
                         MarkerShape::kCircle,
                         s.particle.WithAlpha(0.8f)});
      }
      break;
    default:
      scene.Add(Disk{c, s.vehicle_radius, s.vehicle});
      scene.Add(Disk{c, r * 0.8f, {0, 0, 0, 0}, s.highlight, s.highlight_width});
      break;
  }
}

}  // namespace

float LegendHeight(const MapStyle& style, const LegendOptions& options) {
  const int n = static_cast<int>(EntriesFor(options).size());
  const int rows = (n + options.columns - 1) / std::max(options.columns, 1);
  return rows * style.legend_size * 1.75f + style.legend_size * 0.8f;
}

void AppendLegend(Scene& scene, Rect area, const MapStyle& style, const LegendOptions& options) {
  const std::vector<LegendEntry> entries = EntriesFor(options);
  const int columns = std::max(options.columns, 1);
  const float row_h = style.legend_size * 1.75f;
  const float column_w = area.Width() / columns;
  const float symbol_w = style.legend_size * 2.2f;
  scene.Add(FilledRect{area, Hex(0x000000, 0.25f)});
  scene.Add(
      Polyline{{{area.x0, area.y0}, {area.x1, area.y0}, {area.x1, area.y1}, {area.x0, area.y1}},
               1.0f,
               style.axes.frame.WithAlpha(0.6f),
               0.0f,
               0.0f,
               true});
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const int col = static_cast<int>(e) % columns;
    const int row = static_cast<int>(e) / columns;
    const float x = area.x0 + col * column_w + style.legend_size * 0.6f;
    const float y = area.y0 + style.legend_size * 0.4f + (row + 0.5f) * row_h;
    AppendSymbol(scene, entries[e].kind, {x + symbol_w / 2, y}, symbol_w, style);
    scene.Add(Text{entries[e].label,
                   {x + symbol_w + style.legend_size * 0.6f, y},
                   style.legend_size,
                   style.axes.text,
                   HAlign::kLeft,
                   VAlign::kMiddle});
  }
}

}  // namespace trackcover::render
