#pragma once
// Draws a Scene into an OSMesa (software, llvmpipe) buffer and reads it back. No display or
// GPU needed. Text goes through FreeType with a font from Debian's fonts-dejavu-core.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "trackcover/render/image.hpp"
#include "trackcover/render/scene.hpp"

namespace trackcover::render {

// Something the machine lacks (a font, ffmpeg, a working GL); the message names the Debian
// package that provides it.
class MissingDependencyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf, from fonts-dejavu-core.
std::filesystem::path DefaultFontPath();

// Throws MissingDependencyError naming fonts-dejavu-core when `font` is not a readable file.
void CheckFontAvailable(const std::filesystem::path& font = DefaultFontPath());

class OffscreenRenderer {
 public:
  // Checks on creation that a clear colour reads back: GL calls that do not reach OSMesa
  // (libGL linked first) give blank frames silently, and this turns that into an error.
  OffscreenRenderer(int width, int height, const std::filesystem::path& font = DefaultFontPath());
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const;
  int height() const;
  // The scene must have this renderer's size. The returned image lives until the next call.
  const Image& Render(const Scene& scene);
  std::string GlRendererName() const;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trackcover::render
