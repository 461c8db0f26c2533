#include "glyph_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>
#include <string>

#include "trackcover/render/offscreen_renderer.hpp"

namespace trackcover::render {

namespace {
FT_Face Face(void* f) {
  return static_cast<FT_Face>(f);
}
}  // namespace

GlyphAtlas::GlyphAtlas(const std::filesystem::path& font)
    : pixels_(static_cast<std::size_t>(kSize) * kSize, 0) {
  CheckFontAvailable(font);
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType failed to start");
  library_ = library;
  FT_Face face = nullptr;
  if (FT_New_Face(library, font.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw MissingDependencyError("cannot read the font " + font.string() +
                                 " (Debian package fonts-dejavu-core)");
  }
  face_ = face;
  // The opaque texel block for untextured geometry, sampled at its centre.
  for (int y = 0; y < 4; ++y) std::fill_n(pixels_.begin() + y * kSize, 4, 255);
  shelf_x_ = 6;
}

GlyphAtlas::~GlyphAtlas() {
  FT_Done_Face(Face(face_));
  FT_Done_FreeType(static_cast<FT_Library>(library_));
}

void GlyphAtlas::SetSize(int pixel_size) {
  if (pixel_size == current_size_) return;
  if (FT_Set_Pixel_Sizes(Face(face_), 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    throw std::runtime_error("FreeType cannot set size " + std::to_string(pixel_size));
  }
  current_size_ = pixel_size;
}

FontMetrics GlyphAtlas::Metrics(int pixel_size) {
  SetSize(pixel_size);
  const FT_Size_Metrics& m = Face(face_)->size->metrics;
  return {m.ascender / 64.0f, m.descender / 64.0f};
}

const Glyph& GlyphAtlas::Get(char32_t code, int pixel_size) {
  const auto key = std::make_pair(pixel_size, code);
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  SetSize(pixel_size);
  FT_Face face = Face(face_);
  FT_UInt index = FT_Get_Char_Index(face, code);
  if (index == 0) index = FT_Get_Char_Index(face, U'?');
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) {
    throw std::runtime_error("FreeType cannot render glyph " + std::to_string(code));
  }
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bm = slot->bitmap;
  Glyph g;
  g.width = static_cast<int>(bm.width);
  g.height = static_cast<int>(bm.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
  if (g.width > 0 && g.height > 0) {
    // Shelf packing with a one-texel gap so neighbours never bleed.
    if (shelf_x_ + g.width + 1 > kSize) {
      shelf_y_ += shelf_h_ + 1;
      shelf_x_ = 0;
      shelf_h_ = 0;
    }
    if (shelf_y_ + g.height + 1 > kSize) throw std::runtime_error("glyph atlas is full");
    g.atlas_x = shelf_x_;
    g.atlas_y = shelf_y_;
    for (int row = 0; row < g.height; ++row) {
      const unsigned char* src = bm.buffer + row * bm.pitch;
      std::copy_n(src, g.width, pixels_.begin() + (g.atlas_y + row) * kSize + g.atlas_x);
    }
    shelf_x_ += g.width + 1;
    shelf_h_ = std::max(shelf_h_, g.height);
    dirty_first_ = std::min(dirty_first_, g.atlas_y);
    dirty_last_ = std::max(dirty_last_, g.atlas_y + g.height);
  }
  return glyphs_.emplace(key, g).first->second;
}

std::u32string DecodeUtf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80           ? 0
                      : (c >> 5) == 0x6  ? 1
                      : (c >> 4) == 0xe  ? 2
                      : (c >> 3) == 0x1e ? 3
                                         : -1;
    if (extra < 0 || i + extra >= text.size()) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t code = extra == 0 ? c : c & (0x3f >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const unsigned char cc = static_cast<unsigned char>(text[i + k]);
      if ((cc >> 6) != 0x2) {
        ok = false;
        break;
      }
      code = (code << 6) | (cc & 0x3f);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(code);
    i += extra + 1;
  }
  return out;
}

}  // namespace trackcover::render
