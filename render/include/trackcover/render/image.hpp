#pragma once
// A frame in memory: RGBA bytes, rows top to bottom (as in a PNG, unlike glReadPixels).
#include <cstdint>
#include <vector>

#include "trackcover/render/color.hpp"

namespace trackcover::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4; alpha is 255 after rendering

  const std::uint8_t* Pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  Rgba At(int x, int y) const {
    const std::uint8_t* p = Pixel(x, y);
    return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
  }
};

}  // namespace trackcover::render
