#include "trackcover/render/offscreen_renderer.hpp"

#include <GL/osmesa.h>
#include <unistd.h>

#include <GL/gl.h>
#include <cmath>
#include <string>
#include <variant>

#include "glyph_atlas.hpp"
#include "tessellate.hpp"

namespace trackcover::render {

std::filesystem::path DefaultFontPath() {
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

void CheckFontAvailable(const std::filesystem::path& font) {
  if (::access(font.c_str(), R_OK) != 0) {
    throw MissingDependencyError("font " + font.string() +
                                 " not found: install the Debian package fonts-dejavu-core "
                                 "(tools/apt-packages.txt lists it)");
  }
}

struct OffscreenRenderer::Impl {
  int width = 0;
  int height = 0;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer
  GlyphAtlas atlas;
  GLuint atlas_texture = 0;
  GLuint raster_texture = 0;
  int raster_w = -1, raster_h = -1;
  Mesh mesh;
  Image image;

  Impl(int w, int h, const std::filesystem::path& font) : width(w), height(h), atlas(font) {}

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  void UploadAtlas() {
    const auto [first, last] = atlas.DirtyRows();
    if (first >= last) return;
    glBindTexture(GL_TEXTURE_2D, atlas_texture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, first, GlyphAtlas::kSize, last - first, GL_ALPHA,
                    GL_UNSIGNED_BYTE, atlas.pixels().data() + first * GlyphAtlas::kSize);
    atlas.MarkClean();
  }

  void DrawMesh(GLuint texture) {
    if (mesh.Empty()) return;
    glBindTexture(GL_TEXTURE_2D, texture);
    const Vertex* v = mesh.vertices.data();
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &v->x);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &v->u);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), v->rgba);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT,
                   mesh.indices.data());
    mesh.Clear();
  }

  void Flush() {
    UploadAtlas();
    DrawMesh(atlas_texture);
  }

  void AddText(const Text& text) {
    if (text.text.empty() || text.color.a <= 0) return;
    const int size = std::max(1, static_cast<int>(std::lround(text.size)));
    const std::u32string codes = DecodeUtf8(text.text);
    int advance = 0;
    for (char32_t c : codes) advance += atlas.Get(c, size).advance;
    const FontMetrics fm = atlas.Metrics(size);
    // Text-frame origin: along the reading direction (u) and down across it (v).
    float u = text.h_align == HAlign::kLeft     ? 0.0f
              : text.h_align == HAlign::kCenter ? -advance / 2.0f
                                                : static_cast<float>(-advance);
    float baseline = text.v_align == VAlign::kBaseline ? 0.0f
                     : text.v_align == VAlign::kTop    ? fm.ascender
                     : text.v_align == VAlign::kBottom ? fm.descender
                                                       : (fm.ascender + fm.descender) / 2;
    // Whole pixels, so glyph texels land 1:1 on pixels (nearest sampling, crisp).
    const float ax = std::round(text.anchor.x + (text.vertical ? baseline : u));
    const float ay = std::round(text.anchor.y + (text.vertical ? -u : baseline));
    const auto to_screen = [&](float tu, float tv) -> Point {
      return text.vertical ? Point{ax + tv, ay - tu} : Point{ax + tu, ay + tv};
    };
    const float inv = 1.0f / GlyphAtlas::kSize;
    int pen = 0;
    for (char32_t c : codes) {
      const Glyph& g = atlas.Get(c, size);
      if (g.width > 0) {
        const float u0 = static_cast<float>(pen + g.left);
        const float v0 = static_cast<float>(-g.top);
        const float u1 = u0 + g.width;
        const float v1 = v0 + g.height;
        mesh.AddTexturedQuad(to_screen(u0, v0), to_screen(u1, v0), to_screen(u1, v1),
                             to_screen(u0, v1), g.atlas_x * inv, g.atlas_y * inv,
                             (g.atlas_x + g.width) * inv, (g.atlas_y + g.height) * inv, text.color);
      }
      pen += g.advance;
    }
  }

  void DrawRaster(const Raster& r) {
    if (r.width <= 0 || r.height <= 0 ||
        r.rgba.size() != static_cast<std::size_t>(r.width) * r.height * 4) {
      return;
    }
    Flush();
    glBindTexture(GL_TEXTURE_2D, raster_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (r.width != raster_w || r.height != raster_h) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, r.width, r.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   r.rgba.data());
      raster_w = r.width;
      raster_h = r.height;
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, r.width, r.height, GL_RGBA, GL_UNSIGNED_BYTE,
                      r.rgba.data());
    }
    const GLint filter = r.smooth ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    const Rect& q = r.rect;
    mesh.AddTexturedQuad({q.x0, q.y0}, {q.x1, q.y0}, {q.x1, q.y1}, {q.x0, q.y1}, 0, 0, 1, 1,
                         Hex(0xffffff));
    DrawMesh(raster_texture);
  }

  void SetClip(const Clip& clip) {
    Flush();
    if (!clip.enabled) {
      glDisable(GL_SCISSOR_TEST);
      return;
    }
    // The projection puts scene pixels straight onto window coordinates, so no flip here.
    const int x0 = static_cast<int>(std::floor(clip.rect.x0));
    const int y0 = static_cast<int>(std::floor(clip.rect.y0));
    const int x1 = static_cast<int>(std::ceil(clip.rect.x1));
    const int y1 = static_cast<int>(std::ceil(clip.rect.y1));
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0));
  }
};

OffscreenRenderer::OffscreenRenderer(int width, int height, const std::filesystem::path& font) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument("frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1..16384");
  }
  impl_ = std::make_unique<Impl>(width, height, font);
  Impl& m = *impl_;
  m.buffer.resize(static_cast<std::size_t>(width) * height * 4);
  m.context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (m.context == nullptr) {
    throw MissingDependencyError("OSMesaCreateContextExt failed (Debian package libosmesa6)");
  }
  m.MakeCurrent();
  m.image = {width, height, std::vector<std::uint8_t>(m.buffer.size(), 0)};

  // A clear colour must read back; otherwise the gl* calls go somewhere other than OSMesa.
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::uint8_t probe[4] = {0, 0, 0, 0};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, probe);
  if (std::abs(probe[0] - 51) > 2 || std::abs(probe[1] - 102) > 2 || std::abs(probe[2] - 153) > 2) {
    OSMesaDestroyContext(m.context);
    m.context = nullptr;
    throw MissingDependencyError(
        "OSMesa returned a blank frame: GL calls are not reaching libOSMesa (is libGL or "
        "libOpenGL linked before it?); install libosmesa6-dev and link OSMesa alone");
  }

  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Scene y (down) maps to window y, so glReadPixels' first row (window y = 0) is the scene's
  // top row: the bottom-up read comes out top-down with no flip.
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);

  glGenTextures(1, &m.atlas_texture);
  glBindTexture(GL_TEXTURE_2D, m.atlas_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, GlyphAtlas::kSize, GlyphAtlas::kSize, 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, m.atlas.pixels().data());
  m.atlas.MarkClean();
  glGenTextures(1, &m.raster_texture);
  glBindTexture(GL_TEXTURE_2D, m.raster_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const float solid = 2.0f / GlyphAtlas::kSize;  // centre of the opaque 4x4 block
  m.mesh.SetSolidTexel(solid, solid);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_ && impl_->context != nullptr) {
    if (OSMesaGetCurrentContext() == impl_->context) {
      glDeleteTextures(1, &impl_->atlas_texture);
      glDeleteTextures(1, &impl_->raster_texture);
    }
    OSMesaDestroyContext(impl_->context);
  }
}

int OffscreenRenderer::width() const {
  return impl_->width;
}
int OffscreenRenderer::height() const {
  return impl_->height;
}

std::string OffscreenRenderer::GlRendererName() const {
  impl_->MakeCurrent();
  const GLubyte* name = glGetString(GL_RENDERER);
  return name != nullptr ? reinterpret_cast<const char*>(name) : "";
}

const Image& OffscreenRenderer::Render(const Scene& scene) {
  Impl& m = *impl_;
  if (scene.width != m.width || scene.height != m.height) {
    throw std::invalid_argument("scene is " + std::to_string(scene.width) + "x" +
                                std::to_string(scene.height) + ", renderer " +
                                std::to_string(m.width) + "x" + std::to_string(m.height));
  }
  m.MakeCurrent();
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Frames are opaque: blending must not eat into the cleared alpha of 1.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  m.mesh.Clear();
  for (const Item& item : scene.items) {
    std::visit(
        [&m](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, FilledRect>) m.mesh.AddRect(x);
          if constexpr (std::is_same_v<T, Disk>) m.mesh.AddDisk(x);
          if constexpr (std::is_same_v<T, Polyline>) m.mesh.AddPolyline(x);
          if constexpr (std::is_same_v<T, Marker>) m.mesh.AddMarker(x);
          if constexpr (std::is_same_v<T, Text>) m.AddText(x);
          if constexpr (std::is_same_v<T, Raster>) m.DrawRaster(x);
          if constexpr (std::is_same_v<T, Clip>) m.SetClip(x);
        },
        item);
  }
  m.Flush();
  glDisable(GL_SCISSOR_TEST);
  glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, m.image.rgba.data());
  return m.image;
}

}  // namespace trackcover::render
