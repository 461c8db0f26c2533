#include "trackcover/render/scene.hpp"

#include <algorithm>

namespace trackcover::render {

Mapping::Mapping(double world_x0, double world_x1, double world_y0, double world_y1, Rect pixels)
    : wx0_(world_x0), wx1_(world_x1), wy0_(world_y0), wy1_(world_y1), pixels_(pixels) {
  sx_ = pixels.Width() / std::max(world_x1 - world_x0, 1e-12);
  sy_ = pixels.Height() / std::max(world_y1 - world_y0, 1e-12);
}

Mapping Mapping::FitEqualAspect(double world_x0, double world_x1, double world_y0, double world_y1,
                                Rect area) {
  const double w = std::max(world_x1 - world_x0, 1e-12);
  const double h = std::max(world_y1 - world_y0, 1e-12);
  const double scale = std::min(area.Width() / w, area.Height() / h);
  const float pw = static_cast<float>(w * scale);
  const float ph = static_cast<float>(h * scale);
  const float x0 = area.x0 + (area.Width() - pw) / 2;
  const float y0 = area.y0 + (area.Height() - ph) / 2;
  return Mapping(world_x0, world_x1, world_y0, world_y1, Rect{x0, y0, x0 + pw, y0 + ph});
}

Point Mapping::ToPixel(double x, double y) const {
  return {static_cast<float>(pixels_.x0 + (x - wx0_) * sx_),
          static_cast<float>(pixels_.y1 - (y - wy0_) * sy_)};
}

}  // namespace trackcover::render
