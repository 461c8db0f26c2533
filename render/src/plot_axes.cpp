#include "trackcover/render/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace trackcover::render {

namespace {

double NiceStep(double span, int max_ticks) {
  const double raw = span / std::max(max_ticks - 1, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * power >= raw * (1 - 1e-9)) return m * power;
  }
  return 10.0 * power;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = NiceStep(hi - lo, max_ticks);
  const double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step);; k += 1.0) {
    const double v = k * step;
    if (v > hi + eps) break;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);  // no "-0"
  }
  return ticks;
}

std::string FormatTick(double value, double step) {
  char buffer[32];
  if (value == 0.0) return "0";
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (magnitude < 1e-3 || magnitude >= 1e6) {
    std::snprintf(buffer, sizeof buffer, "%.2g", value);  // 1.2e-04
    return buffer;
  }
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
             1e-6 * std::pow(10.0, decimals)) {
    ++decimals;
  }
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void AppendAxes(Scene& scene, const Mapping& mapping, const AxesLabels& labels,
                const AxesStyle& style) {
  const Rect& r = mapping.pixels();
  const float tick = style.tick_length;
  const float gap = style.font_size * 0.35f;
  const auto step_of = [](const std::vector<double>& t) {
    return t.size() > 1 ? t[1] - t[0] : 1.0;
  };

  const std::vector<double> xt =
      NiceTicks(mapping.world_x0(), mapping.world_x1(), labels.max_x_ticks);
  for (double v : xt) {
    const float x = mapping.ToPixel(v, mapping.world_y0()).x;
    if (style.grid.a > 0) scene.Add(Polyline{{{x, r.y0}, {x, r.y1}}, 1.0f, style.grid});
    scene.Add(Polyline{{{x, r.y1}, {x, r.y1 + tick}}, style.line_width, style.frame});
    scene.Add(Text{FormatTick(v, step_of(xt)),
                   {x, r.y1 + tick + gap},
                   style.font_size,
                   style.text,
                   HAlign::kCenter,
                   VAlign::kTop});
  }
  const std::vector<double> yt =
      NiceTicks(mapping.world_y0(), mapping.world_y1(), labels.max_y_ticks);
  float widest = 0.0f;
  for (double v : yt) {
    const float y = mapping.ToPixel(mapping.world_x0(), v).y;
    const std::string text = FormatTick(v, step_of(yt));
    widest = std::max(widest, static_cast<float>(text.size()));
    if (style.grid.a > 0) scene.Add(Polyline{{{r.x0, y}, {r.x1, y}}, 1.0f, style.grid});
    scene.Add(Polyline{{{r.x0 - tick, y}, {r.x0, y}}, style.line_width, style.frame});
    scene.Add(Text{text,
                   {r.x0 - tick - gap, y},
                   style.font_size,
                   style.text,
                   HAlign::kRight,
                   VAlign::kMiddle});
  }
  scene.Add(Polyline{{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}},
                     style.line_width,
                     style.frame,
                     0.0f,
                     0.0f,
                     true});
  if (!labels.x.empty()) {
    scene.Add(Text{labels.x,
                   {(r.x0 + r.x1) / 2, r.y1 + tick + gap * 2 + style.font_size * 1.1f},
                   style.font_size,
                   style.text,
                   HAlign::kCenter,
                   VAlign::kTop});
  }
  if (!labels.y.empty()) {
    // Digits are ~0.6 em wide in DejaVu Sans; clear the widest tick label.
    const float x = r.x0 - tick - gap * 2 - widest * style.font_size * 0.62f;
    scene.Add(Text{labels.y,
                   {x, (r.y0 + r.y1) / 2},
                   style.font_size,
                   style.text,
                   HAlign::kCenter,
                   VAlign::kBottom,
                   true});
  }
}

void AppendColorBar(Scene& scene, Rect bar, double max_value, const std::string& label,
                    const AxesStyle& style) {
  Raster gradient{bar, 1, 256, {}, true};
  gradient.rgba.reserve(256 * 4);
  for (int row = 0; row < 256; ++row) {
    const Rgba c = HeatColor(1.0 - (row + 0.5) / 256.0);  // row 0 at the top is the maximum
    for (float v : {c.r, c.g, c.b, 1.0f}) gradient.rgba.push_back(ToByte(v));
  }
  scene.Add(std::move(gradient));
  scene.Add(Polyline{{{bar.x0, bar.y0}, {bar.x1, bar.y0}, {bar.x1, bar.y1}, {bar.x0, bar.y1}},
                     style.line_width,
                     style.frame,
                     0.0f,
                     0.0f,
                     true});
  const Mapping m(0.0, 1.0, 0.0, max_value > 0 ? max_value : 1.0, bar);
  const std::vector<double> ticks = NiceTicks(0.0, max_value > 0 ? max_value : 1.0, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  float widest = 0.0f;
  for (double v : ticks) {
    const float y = m.ToPixel(0.0, v).y;
    const std::string text = FormatTick(v, step);
    widest = std::max(widest, static_cast<float>(text.size()));
    scene.Add(
        Polyline{{{bar.x1, y}, {bar.x1 + style.tick_length, y}}, style.line_width, style.frame});
    scene.Add(Text{text,
                   {bar.x1 + style.tick_length * 1.8f, y},
                   style.font_size,
                   style.text,
                   HAlign::kLeft,
                   VAlign::kMiddle});
  }
  if (!label.empty()) {
    const float x = bar.x1 + style.tick_length * 2.5f + widest * style.font_size * 0.62f;
    scene.Add(Text{label,
                   {x, (bar.y0 + bar.y1) / 2},
                   style.font_size,
                   style.text,
                   HAlign::kCenter,
                   VAlign::kTop,
                   true});
  }
}

}  // namespace trackcover::render
