#pragma once
// Straight-alpha colours and the heat map's colour scale.
#include <cstdint>

namespace trackcover::render {

struct Rgba {
  float r = 0.0f;  // 0..1, sRGB as stored in the frame
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;  // 1 = opaque
  Rgba WithAlpha(float alpha) const { return {r, g, b, alpha}; }
};

// 0xRRGGBB, opaque unless `alpha` says otherwise.
constexpr Rgba Hex(std::uint32_t rgb, float alpha = 1.0f) {
  return {static_cast<float>((rgb >> 16) & 0xff) / 255.0f,
          static_cast<float>((rgb >> 8) & 0xff) / 255.0f, static_cast<float>(rgb & 0xff) / 255.0f,
          alpha};
}

// `top` composited over an opaque `bottom`, as the GL blend does.
Rgba Over(const Rgba& top, const Rgba& bottom);

// Inferno-like, black -> purple -> orange -> pale yellow. Its luma rises strictly with the
// value, so the brightest heat-map pixel is where the density is highest.
Rgba HeatColor(double fraction);  // fraction clamped to [0, 1]

std::uint8_t ToByte(float channel);  // 0..1 -> 0..255, rounded and clamped

}  // namespace trackcover::render
