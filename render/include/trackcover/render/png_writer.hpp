#pragma once
// PNG encoding through libpng. The alpha channel is dropped (frames are opaque).
#include <filesystem>
#include <string>

#include "trackcover/render/image.hpp"

namespace trackcover::render {

struct PngOptions {
  // Video frames want speed: level 1 with no row filter is ~7 ms at 1280x720, a third of the
  // default's time. Stills for the docs want size: level 9 with adaptive filters.
  int compression_level = 1;
  bool filter_rows = false;
  static PngOptions Small() { return {9, true}; }
};

std::string EncodePng(const Image& image, const PngOptions& options = {});

// Atomically (temporary name, then rename), so a frame file is whole or absent.
void WritePng(const std::filesystem::path& path, const Image& image,
              const PngOptions& options = {});

// For tests: decodes an 8-bit RGB or RGBA PNG into RGBA.
Image ReadPng(const std::filesystem::path& path);

}  // namespace trackcover::render
