#pragma once
// FreeType glyphs rasterised on demand into one 8-bit coverage atlas that the renderer keeps
// as a GL texture; texel (0, 0)..(1, 1) is always opaque for untextured shapes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

namespace trackcover::render {

struct Glyph {
  int atlas_x = 0, atlas_y = 0;  // top-left texel of the bitmap
  int width = 0, height = 0;     // bitmap size (0 for blanks)
  int left = 0, top = 0;         // bitmap offset from the pen: right, and up from the baseline
  int advance = 0;               // pen advance, whole pixels (hinted)
};

struct FontMetrics {
  float ascender = 0.0f;   // above the baseline, px
  float descender = 0.0f;  // below the baseline, px (negative)
};

class GlyphAtlas {
 public:
  static constexpr int kSize = 2048;

  explicit GlyphAtlas(const std::filesystem::path& font);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  const Glyph& Get(char32_t code, int pixel_size);
  FontMetrics Metrics(int pixel_size);

  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  // Rows [first, last) changed since the last MarkClean; first >= last when none did.
  std::pair<int, int> DirtyRows() const { return {dirty_first_, dirty_last_}; }
  void MarkClean() {
    dirty_first_ = kSize;
    dirty_last_ = 0;
  }

 private:
  void SetSize(int pixel_size);

  void* library_ = nullptr;  // FT_Library, kept opaque so FreeType stays out of the header
  void* face_ = nullptr;     // FT_Face
  int current_size_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;
  std::vector<std::uint8_t> pixels_;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_h_ = 0;
  int dirty_first_ = 0, dirty_last_ = kSize;
};

// UTF-8 to code points; malformed bytes become U+FFFD.
std::u32string DecodeUtf8(std::string_view text);

}  // namespace trackcover::render
