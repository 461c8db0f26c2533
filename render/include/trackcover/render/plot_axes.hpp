#pragma once
// Plot furniture drawn by the project's own renderer: nice tick values, axes with labels, a
// vertical colour bar. Pure scene building.
#include <string>
#include <vector>

#include "trackcover/render/scene.hpp"

namespace trackcover::render {

// Round tick values (1, 2, 2.5 or 5 times a power of ten) covering [lo, hi], at most about
// `max_ticks` of them, all inside the closed interval.
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);

// Tick text with as many decimals as the tick step needs ("0", "2.5", "1e-04" for tiny steps).
std::string FormatTick(double value, double step);

struct AxesStyle {
  Rgba frame = Hex(0x9aa0a6);
  Rgba text = Hex(0xe8eaed);
  Rgba grid = Hex(0xffffff, 0.0f);  // transparent: no grid lines
  float font_size = 12.0f;
  float tick_length = 5.0f;
  float line_width = 1.0f;
};

struct AxesLabels {
  std::string x;
  std::string y;
  int max_x_ticks = 7;
  int max_y_ticks = 6;
};

// Frame around the mapping's pixel rectangle, outward ticks with values, axis labels below
// and to the left.
void AppendAxes(Scene& scene, const Mapping& mapping, const AxesLabels& labels,
                const AxesStyle& style);

// A vertical gradient from HeatColor(0) at the bottom to HeatColor(1) at the top, with ticks
// for values 0..max on the right and a vertical label beyond them.
void AppendColorBar(Scene& scene, Rect bar, double max_value, const std::string& label,
                    const AxesStyle& style);

}  // namespace trackcover::render
