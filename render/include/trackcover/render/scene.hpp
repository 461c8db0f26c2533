#pragma once
// The abstract scene: what to draw, in pixels, with no GL in sight. Builders (frame_scene.hpp,
// figure_scenes.hpp) make one from a world state; OffscreenRenderer draws it. Coordinates are
// image pixels: origin at the top-left corner, y down, pixel (i, j) covering [i, i+1) x [j, j+1).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "trackcover/render/color.hpp"

namespace trackcover::render {

struct Point {
  float x = 0.0f;
  float y = 0.0f;
};

struct Rect {
  float x0 = 0.0f;  // left
  float y0 = 0.0f;  // top
  float x1 = 0.0f;  // right
  float y1 = 0.0f;  // bottom
  float Width() const { return x1 - x0; }
  float Height() const { return y1 - y0; }
  bool Contains(Point p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
};

struct FilledRect {
  Rect rect;
  Rgba color;
};

// A filled disk with an optional outline ring centred on the rim; both edges anti-aliased.
struct Disk {
  Point center;
  float radius = 1.0f;
  Rgba fill;
  Rgba outline = {0, 0, 0, 0};
  float outline_width = 0.0f;
};

// An anti-aliased stroke with mitred joins; dashed when `dash` > 0 (on and off lengths, px).
struct Polyline {
  std::vector<Point> points;
  float width = 1.0f;
  Rgba color;
  float dash = 0.0f;
  float gap = 0.0f;
  bool closed = false;
};

enum class MarkerShape { kCircle, kSquare, kDiamond, kTriangle, kCross, kPlus, kStar };

// A symbol of fixed pixel size; `size` is its full width. Crosses and pluses are strokes.
struct Marker {
  Point center;
  float size = 8.0f;
  MarkerShape shape = MarkerShape::kCircle;
  Rgba fill;
  Rgba outline = {0, 0, 0, 0};
  float outline_width = 0.0f;
};

// An RGBA image stretched over `rect`, row 0 at the top; bilinear when `smooth`.
struct Raster {
  Rect rect;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
  bool smooth = true;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kBaseline, kTop, kMiddle, kBottom };

// UTF-8 text at `anchor`; `vertical` turns it 90 degrees counter-clockwise (reads upwards).
struct Text {
  std::string text;
  Point anchor;
  float size = 14.0f;  // pixel height of the em square
  Rgba color;
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kBaseline;
  bool vertical = false;
};

// Items after a Clip are cut to `rect` (none when !enabled), until the next Clip.
struct Clip {
  bool enabled = false;
  Rect rect;
};

using Item = std::variant<FilledRect, Disk, Polyline, Marker, Raster, Text, Clip>;

// Painter's order: later items are drawn over earlier ones.
struct Scene {
  int width = 0;
  int height = 0;
  Rgba background = Hex(0x000000);
  std::vector<Item> items;

  template <typename T>
  void Add(T item) {
    items.emplace_back(std::move(item));
  }
};

// World (metres, y up) to pixels (y down) over a plot rectangle; x and y scales may differ.
class Mapping {
 public:
  Mapping() = default;
  Mapping(double world_x0, double world_x1, double world_y0, double world_y1, Rect pixels);
  // The largest rectangle inside `area` with equal x and y scales, centred in it.
  static Mapping FitEqualAspect(double world_x0, double world_x1, double world_y0, double world_y1,
                                Rect area);

  Point ToPixel(double x, double y) const;
  float ScaleX() const { return static_cast<float>(sx_); }  // pixels per world unit
  float ScaleY() const { return static_cast<float>(sy_); }
  const Rect& pixels() const { return pixels_; }
  double world_x0() const { return wx0_; }
  double world_x1() const { return wx1_; }
  double world_y0() const { return wy0_; }
  double world_y1() const { return wy1_; }

 private:
  double wx0_ = 0.0, wx1_ = 1.0, wy0_ = 0.0, wy1_ = 1.0;
  Rect pixels_{0, 0, 1, 1};
  double sx_ = 1.0, sy_ = 1.0;
};

}  // namespace trackcover::render
