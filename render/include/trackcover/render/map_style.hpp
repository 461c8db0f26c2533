#pragma once
// Colours and sizes of everything drawn on the region map; one place so frames, figures and
// tests agree. Sizes are pixels at a 720-pixel-high frame and scale with the frame.
#include "trackcover/render/color.hpp"
#include "trackcover/render/plot_axes.hpp"

namespace trackcover::render {

struct MapStyle {
  Rgba page = Hex(0x15171c);
  Rgba region = HeatColor(0.0);  // zero density
  Rgba title = Hex(0xf1f3f4);
  Rgba subtitle = Hex(0xbdc1c6);
  AxesStyle axes;

  Rgba fov_fill = Hex(0x26c6da, 0.30f);
  Rgba fov_outline = Hex(0x4dd0e1, 0.95f);
  Rgba fov_detecting_fill = Hex(0x76ff03, 0.55f);
  Rgba fov_detecting_outline = Hex(0xb2ff59);
  Rgba vehicle = Hex(0xe0f7fa);
  Rgba trail = Hex(0x4dd0e1, 0.65f);
  Rgba planned = Hex(0xb3e5fc, 0.55f);
  Rgba target = Hex(0xffffff);
  Rgba target_outline = Hex(0x000000, 0.85f);
  Rgba target_track = Hex(0xffffff, 0.80f);
  Rgba detection = Hex(0x76ff03);
  Rgba false_alarm = Hex(0xff4081);
  Rgba particle = Hex(0xffd54f);  // a belief particle of average weight; alpha grows with it
  Rgba contact = Hex(0xff9100);
  Rgba highlight = Hex(0xff1744);

  float vehicle_radius = 2.5f;
  float fov_min_radius = 2.0f;  // a FoV smaller than this on screen is drawn this big
  float fov_outline_width = 1.2f;
  float trail_width = 1.4f;
  float planned_width = 1.0f;
  float planned_dash = 5.0f;
  float planned_gap = 4.0f;
  float target_size = 13.0f;
  float target_track_width = 1.6f;
  float event_size = 8.0f;
  float particle_size = 3.2f;
  float highlight_width = 2.0f;
  float title_size = 22.0f;
  float subtitle_size = 15.0f;
  float legend_size = 14.0f;

  // The same style with every size multiplied by `factor`.
  MapStyle Scaled(float factor) const;
};

}  // namespace trackcover::render
