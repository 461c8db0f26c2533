#include "trackcover/render/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace trackcover::render {

Rgba Over(const Rgba& top, const Rgba& bottom) {
  const float a = top.a;
  return {top.r * a + bottom.r * (1 - a), top.g * a + bottom.g * (1 - a),
          top.b * a + bottom.b * (1 - a), 1.0f};
}

Rgba HeatColor(double fraction) {
  // Inferno sampled at 0, 0.1, .., 1; linear between samples keeps the luma increasing.
  static constexpr std::array<std::uint32_t, 11> kStops = {0x000004, 0x160b39, 0x420a68, 0x6a176e,
                                                           0x932667, 0xbc3754, 0xdd513a, 0xf37819,
                                                           0xfca50a, 0xf6d746, 0xfcffa4};
  const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * 10.0;
  const int i = std::min(static_cast<int>(f), 9);
  const float w = static_cast<float>(f - i);
  const Rgba a = Hex(kStops[i]);
  const Rgba b = Hex(kStops[i + 1]);
  return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w, 1.0f};
}

std::uint8_t ToByte(float channel) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

}  // namespace trackcover::render
