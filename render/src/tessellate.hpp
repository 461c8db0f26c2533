#pragma once
// Scene shapes to indexed triangles with a one-pixel alpha fringe: anti-aliasing by geometry,
// because GL_MULTISAMPLE does nothing on the OSMesa buffer and a multisample FBO costs ~2.4x.
// Pure (no GL), so the geometry is testable on its own.
#include <cstdint>
#include <vector>

#include "trackcover/render/scene.hpp"

namespace trackcover::render {

struct Vertex {
  float x, y;  // scene pixels
  float u, v;  // texture coordinates; untextured shapes point at an opaque texel
  std::uint8_t rgba[4];
};

class Mesh {
 public:
  // Where untextured shapes sample the bound texture (an always-opaque texel).
  void SetSolidTexel(float u, float v) {
    solid_u_ = u;
    solid_v_ = v;
  }
  void Clear() {
    vertices.clear();
    indices.clear();
  }
  bool Empty() const { return indices.empty(); }

  void AddRect(const FilledRect& rect);
  void AddDisk(const Disk& disk);
  void AddPolyline(const Polyline& line);
  void AddMarker(const Marker& marker);
  // A textured quad with corners a (u0, v0), b (u1, v0), c (u1, v1), d (u0, v1).
  void AddTexturedQuad(Point a, Point b, Point c, Point d, float u0, float v0, float u1, float v1,
                       const Rgba& color);

  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;

 private:
  std::uint32_t Push(float x, float y, const Rgba& color, float alpha_scale = 1.0f);
  void Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void Quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);
  void Annulus(Point c, float r, float width, const Rgba& color, int segments);
  void FillDisk(Point c, float r, const Rgba& color, int segments);
  void FillPolygon(const std::vector<Point>& polygon, const Rgba& color);
  void Stroke(const std::vector<Point>& points, bool closed, float width, const Rgba& color);

  float solid_u_ = 0.0f;
  float solid_v_ = 0.0f;
};

// Points closer than `min_distance` to the previous kept point are dropped (a parked
// vehicle's trail repeats one position hundreds of times).
std::vector<Point> DropNearDuplicates(const std::vector<Point>& points, float min_distance);

// The "on" pieces of a dashed path, by arc length.
std::vector<std::vector<Point>> SplitDashes(const std::vector<Point>& points, float dash,
                                            float gap);

}  // namespace trackcover::render
