#include "tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trackcover::render {

namespace {

constexpr float kFringe = 0.5f;  // half the anti-aliasing ramp: coverage goes 1 -> 0 over 1 px

Point Sub(Point a, Point b) {
  return {a.x - b.x, a.y - b.y};
}
float Length(Point a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
Point Normalized(Point a) {
  const float l = Length(a);
  return l > 0 ? Point{a.x / l, a.y / l} : Point{0, 0};
}
Point Perp(Point d) {
  return {-d.y, d.x};
}

int SegmentsFor(float radius) {
  // Chord error radius * (1 - cos(pi / n)) stays under ~0.15 px.
  return std::clamp(static_cast<int>(std::ceil(6.0f * std::sqrt(radius + 1.0f))), 12, 256);
}

}  // namespace

std::uint32_t Mesh::Push(float x, float y, const Rgba& color, float alpha_scale) {
  vertices.push_back(
      {x,
       y,
       solid_u_,
       solid_v_,
       {ToByte(color.r), ToByte(color.g), ToByte(color.b), ToByte(color.a * alpha_scale)}});
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

void Mesh::Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.insert(indices.end(), {a, b, c});
}

void Mesh::Quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  indices.insert(indices.end(), {a, b, c, a, c, d});
}

void Mesh::AddRect(const FilledRect& rect) {
  // Axis-aligned and usually on pixel edges: hard edges are exact there.
  const Rect& r = rect.rect;
  const std::uint32_t a = Push(r.x0, r.y0, rect.color);
  const std::uint32_t b = Push(r.x1, r.y0, rect.color);
  const std::uint32_t c = Push(r.x1, r.y1, rect.color);
  const std::uint32_t d = Push(r.x0, r.y1, rect.color);
  Quad(a, b, c, d);
}

void Mesh::FillDisk(Point c, float r, const Rgba& color, int segments) {
  // A solid fan to r - 0.5 and a ramp to r + 0.5; a disk under a pixel wide fades as a whole.
  const float inner = std::max(r - kFringe, 0.0f);
  const float outer = r + kFringe;
  const float core_alpha = r >= kFringe ? 1.0f : (r / kFringe) * (r / kFringe);
  const std::uint32_t center = Push(c.x, c.y, color, core_alpha);
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int s = 0; s < segments; ++s) {
    const float t = 2.0f * std::numbers::pi_v<float> * s / segments;
    const float cx = std::cos(t), sy = std::sin(t);
    Push(c.x + inner * cx, c.y + inner * sy, color, core_alpha);
    Push(c.x + outer * cx, c.y + outer * sy, color, 0.0f);
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t i0 = first + 2 * s;
    const std::uint32_t i1 = first + 2 * ((s + 1) % segments);
    Triangle(center, i0, i1);
    Quad(i0, i0 + 1, i1 + 1, i1);
  }
}

void Mesh::Annulus(Point c, float r, float width, const Rgba& color, int segments) {
  const float h = std::max(width / 2, kFringe);
  const float scale = std::min(width, 1.0f);  // a hairline keeps its coverage, not its width
  const float radii[4] = {std::max(r - h - kFringe, 0.0f), std::max(r - h + kFringe, 0.0f),
                          r + h - kFringe, r + h + kFringe};
  const float alphas[4] = {0.0f, scale, scale, 0.0f};
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int s = 0; s < segments; ++s) {
    const float t = 2.0f * std::numbers::pi_v<float> * s / segments;
    const float cx = std::cos(t), sy = std::sin(t);
    for (int k = 0; k < 4; ++k) Push(c.x + radii[k] * cx, c.y + radii[k] * sy, color, alphas[k]);
  }
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = first + 4 * s;
    const std::uint32_t b = first + 4 * ((s + 1) % segments);
    for (std::uint32_t k = 0; k < 3; ++k) Quad(a + k, a + k + 1, b + k + 1, b + k);
  }
}

void Mesh::AddDisk(const Disk& disk) {
  const int segments = SegmentsFor(disk.radius);
  if (disk.fill.a > 0) FillDisk(disk.center, disk.radius, disk.fill, segments);
  if (disk.outline.a > 0 && disk.outline_width > 0) {
    Annulus(disk.center, disk.radius, disk.outline_width, disk.outline, segments);
  }
}

void Mesh::FillPolygon(const std::vector<Point>& polygon, const Rgba& color) {
  // Star-shaped about the centroid (every marker is): a fan, with a fringe along the
  // vertex normals.
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return;
  Point centroid{0, 0};
  for (const Point& p : polygon) centroid = {centroid.x + p.x / n, centroid.y + p.y / n};
  const std::uint32_t center = Push(centroid.x, centroid.y, color);
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < n; ++i) {
    const Point p = polygon[i];
    const Point out = Normalized(Sub(p, centroid));
    Push(p.x - kFringe * out.x, p.y - kFringe * out.y, color);
    Push(p.x + kFringe * out.x, p.y + kFringe * out.y, color, 0.0f);
  }
  for (int i = 0; i < n; ++i) {
    const std::uint32_t i0 = first + 2 * i;
    const std::uint32_t i1 = first + 2 * ((i + 1) % n);
    Triangle(center, i0, i1);
    Quad(i0, i0 + 1, i1 + 1, i1);
  }
}

void Mesh::Stroke(const std::vector<Point>& points, bool closed, float width, const Rgba& color) {
  const int n = static_cast<int>(points.size());
  if (n < 2 || color.a <= 0) return;
  const float h = std::max(width / 2, kFringe);
  const float scale = std::min(width, 1.0f);
  const float offsets[4] = {-(h + kFringe), -(h - kFringe), h - kFringe, h + kFringe};
  const float alphas[4] = {0.0f, scale, scale, 0.0f};
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i < n; ++i) {
    // Mitred join: the bisector of the two segment normals, lengthened (up to 3x) so the
    // stroke keeps its width round the corner.
    const bool has_prev = i > 0 || closed;
    const bool has_next = i < n - 1 || closed;
    const Point prev = points[(i - 1 + n) % n];
    const Point next = points[(i + 1) % n];
    const Point n0 = has_prev ? Perp(Normalized(Sub(points[i], prev))) : Point{0, 0};
    const Point n1 = has_next ? Perp(Normalized(Sub(next, points[i]))) : Point{0, 0};
    Point m = Normalized({n0.x + n1.x, n0.y + n1.y});
    if (Length(m) == 0) m = has_prev ? n0 : n1;
    const Point ref = has_prev ? n0 : n1;
    const float cosine = m.x * ref.x + m.y * ref.y;
    const float miter = cosine > 1.0f / 3.0f ? 1.0f / cosine : 3.0f;
    for (int k = 0; k < 4; ++k) {
      Push(points[i].x + m.x * offsets[k] * miter, points[i].y + m.y * offsets[k] * miter, color,
           alphas[k]);
    }
  }
  const int segments = closed ? n : n - 1;
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t a = first + 4 * i;
    const std::uint32_t b = first + 4 * ((i + 1) % n);
    for (std::uint32_t k = 0; k < 3; ++k) Quad(a + k, a + k + 1, b + k + 1, b + k);
  }
}

void Mesh::AddPolyline(const Polyline& line) {
  std::vector<Point> points = DropNearDuplicates(line.points, 0.3f);
  if (line.closed && points.size() > 2 && Length(Sub(points.front(), points.back())) < 0.3f) {
    points.pop_back();
  }
  if (line.dash > 0 && line.gap > 0) {
    std::vector<Point> path = points;
    if (line.closed && !path.empty()) path.push_back(path.front());
    for (const std::vector<Point>& piece : SplitDashes(path, line.dash, line.gap)) {
      Stroke(piece, false, line.width, line.color);
    }
    return;
  }
  Stroke(points, line.closed && points.size() > 2, line.width, line.color);
}

void Mesh::AddMarker(const Marker& m) {
  const float r = m.size / 2;
  const Point c = m.center;
  std::vector<Point> polygon;
  switch (m.shape) {
    case MarkerShape::kCircle:
      AddDisk(Disk{c, r, m.fill, m.outline, m.outline_width});
      return;
    case MarkerShape::kCross:
    case MarkerShape::kPlus: {
      const float w = m.outline_width > 0 ? m.outline_width : m.size * 0.2f;
      const float d = m.shape == MarkerShape::kCross ? r * 0.7071f : r;
      if (m.shape == MarkerShape::kCross) {
        Stroke({{c.x - d, c.y - d}, {c.x + d, c.y + d}}, false, w, m.fill);
        Stroke({{c.x - d, c.y + d}, {c.x + d, c.y - d}}, false, w, m.fill);
      } else {
        Stroke({{c.x - d, c.y}, {c.x + d, c.y}}, false, w, m.fill);
        Stroke({{c.x, c.y - d}, {c.x, c.y + d}}, false, w, m.fill);
      }
      return;
    }
    case MarkerShape::kSquare:
      polygon = {{c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}, {c.x - r, c.y + r}};
      break;
    case MarkerShape::kDiamond:
      polygon = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
      break;
    case MarkerShape::kTriangle:
      polygon = {
          {c.x, c.y - r}, {c.x + r * 0.866f, c.y + r * 0.5f}, {c.x - r * 0.866f, c.y + r * 0.5f}};
      break;
    case MarkerShape::kStar:
      for (int k = 0; k < 10; ++k) {
        const float t = std::numbers::pi_v<float> * (k / 5.0f - 0.5f);  // first point up
        const float radius = k % 2 == 0 ? r : r * 0.45f;
        polygon.push_back({c.x + radius * std::cos(t), c.y + radius * std::sin(t)});
      }
      break;
  }
  FillPolygon(polygon, m.fill);
  if (m.outline.a > 0 && m.outline_width > 0) Stroke(polygon, true, m.outline_width, m.outline);
}

void Mesh::AddTexturedQuad(Point a, Point b, Point c, Point d, float u0, float v0, float u1,
                           float v1, const Rgba& color) {
  const auto push = [&](Point p, float u, float v) {
    vertices.push_back(
        {p.x, p.y, u, v, {ToByte(color.r), ToByte(color.g), ToByte(color.b), ToByte(color.a)}});
    return static_cast<std::uint32_t>(vertices.size() - 1);
  };
  const std::uint32_t ia = push(a, u0, v0);
  const std::uint32_t ib = push(b, u1, v0);
  const std::uint32_t ic = push(c, u1, v1);
  const std::uint32_t id = push(d, u0, v1);
  Quad(ia, ib, ic, id);
}

std::vector<Point> DropNearDuplicates(const std::vector<Point>& points, float min_distance) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const Point& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!out.empty() && Length(Sub(p, out.back())) < min_distance) continue;
    out.push_back(p);
  }
  // Keep the true end point (the vehicle's current position) even if it is very close.
  if (out.size() >= 1 && !points.empty() && std::isfinite(points.back().x) &&
      std::isfinite(points.back().y) &&
      (out.back().x != points.back().x || out.back().y != points.back().y)) {
    if (out.size() > 1) {
      out.back() = points.back();
    } else {
      out.push_back(points.back());
    }
  }
  return out;
}

std::vector<std::vector<Point>> SplitDashes(const std::vector<Point>& points, float dash,
                                            float gap) {
  std::vector<std::vector<Point>> pieces;
  if (points.size() < 2) return pieces;
  bool on = true;
  float left = dash;  // length remaining in the current dash or gap
  std::vector<Point> current{points.front()};
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point a = points[i - 1];
    const Point b = points[i];
    float seg = Length(Sub(b, a));
    while (seg > 0) {
      const float take = std::min(seg, left);
      const float t = take / seg;
      const Point p{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
      if (on) current.push_back(p);
      seg -= take;
      left -= take;
      a = p;
      if (left <= 0) {
        if (on && current.size() > 1) pieces.push_back(std::move(current));
        current.clear();
        on = !on;
        left = on ? dash : gap;
        if (on) current.push_back(a);
      }
    }
  }
  if (on && current.size() > 1) pieces.push_back(std::move(current));
  return pieces;
}

}  // namespace trackcover::render
