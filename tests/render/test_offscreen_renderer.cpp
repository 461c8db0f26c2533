// Pixels from OSMesa: where a vehicle's disk lands, where the heat map peaks, row order in the
// PNG, anti-aliased edges, text placement and clipping; and never a blank frame.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>

#include "render_test_support.hpp"
#include "trackcover/render/density_grid.hpp"
#include "trackcover/render/figure_scenes.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/png_writer.hpp"

using namespace trackcover;
using namespace trackcover::render;

namespace {

FrameState OneVehicle(Eigen::Vector2d position, bool detecting) {
  FrameState s;
  s.scenario = "unit";
  s.planner = "none";
  s.region = {0, 100, 0, 60};
  VehicleView v;
  v.position = position;
  v.fov_radius = 8.0;
  v.detecting = detecting;
  v.trail = {position};
  s.vehicles.push_back(v);
  return s;
}

}  // namespace

TEST_CASE("the renderer is OSMesa's software rasteriser", "[render][gl]") {
  OffscreenRenderer renderer(64, 48);
  const std::string name = renderer.GlRendererName();
  INFO(name);
  CHECK((name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos));
}

TEST_CASE("a vehicle's FoV disk is at its position and background elsewhere", "[render][gl]") {
  const int w = 640, h = 360;
  OffscreenRenderer renderer(w, h);
  const MapStyle style;
  const Eigen::Vector2d at(30, 20);
  for (bool detecting : {false, true}) {
    const FrameState state = OneVehicle(at, detecting);
    const Image& image = renderer.Render(BuildFrameScene(state, w, h));
    REQUIRE(image.width == w);
    REQUIRE(image.height == h);
    const Mapping map = ComputeFrameLayout(w, h, state.region).map;
    const Point c = map.ToPixel(at.x(), at.y());
    const float r = 8.0f * map.ScaleX();
    REQUIRE(r > 20);
    const Rgba fill = detecting ? style.fov_detecting_fill : style.fov_fill;
    const Rgba expected = Over(fill, style.region);
    // Inside the disk, clear of the centre dot and the rim, in all four directions.
    for (auto [dx, dy] : {std::pair{0.6f, 0.0f}, {-0.6f, 0.0f}, {0.0f, 0.6f}, {0.0f, -0.6f}}) {
      const Rgba got = image.At(static_cast<int>(c.x + dx * r), static_cast<int>(c.y + dy * r));
      INFO("detecting " << detecting << " offset " << dx << "," << dy);
      CHECK(testing::Near(got, expected));
    }
    // Region background far from the vehicle, page background in the bottom-right corner.
    const Point far = map.ToPixel(85, 45);
    CHECK(testing::Near(image.At(static_cast<int>(far.x), static_cast<int>(far.y)), style.region));
    CHECK(testing::Near(image.At(w - 3, h - 3), style.page));
    // Just outside the rim (plus its outline and fringe) is background again.
    const Rgba outside = image.At(static_cast<int>(c.x + r + 4), static_cast<int>(c.y));
    CHECK(testing::Near(outside, style.region));
  }
}

TEST_CASE("the heat map's brightest pixel is at the pdf's mode", "[render][gl]") {
  const int w = 640, h = 360;
  OffscreenRenderer renderer(w, h);
  FrameState state = OneVehicle({0, 0}, false);
  state.vehicles.clear();
  // Off-centre in both axes, so a flipped or transposed raster would peak elsewhere.
  const Eigen::Vector2d mode(62.5, 23.5);
  state.density = GaussianDensity(0, 0, 1, 100, 60, mode, 6.0);
  const Image& image = renderer.Render(BuildFrameScene(state, w, h));
  const Mapping map = ComputeFrameLayout(w, h, state.region).map;
  const Rect& r = map.pixels();
  float best = -1;
  int bx = 0, by = 0;
  for (int y = static_cast<int>(r.y0) + 3; y < static_cast<int>(r.y1) - 3; ++y) {
    for (int x = static_cast<int>(r.x0) + 3; x < static_cast<int>(r.x1) - 3; ++x) {
      const float l = testing::Luma(image.At(x, y));
      if (l > best) {
        best = l;
        bx = x;
        by = y;
      }
    }
  }
  const Point expected = map.ToPixel(mode.x(), mode.y());
  INFO("brightest at " << bx << "," << by << ", mode at " << expected.x << "," << expected.y);
  CHECK(std::hypot(bx + 0.5f - expected.x, by + 0.5f - expected.y) < 3.0f);
  CHECK(best > 0.9f);  // the top of the colour scale
  // Far from the mode the density is ~0: the colour of zero.
  const Point corner = map.ToPixel(5, 55);
  CHECK(testing::Luma(image.At(static_cast<int>(corner.x), static_cast<int>(corner.y))) < 0.05f);
}

TEST_CASE("PNG frames have the right size and row order", "[render][gl][png]") {
  const int w = 66, h = 40;  // not a multiple of 4 or 8: no hidden row padding
  OffscreenRenderer renderer(w, h);
  Scene scene;
  scene.width = w;
  scene.height = h;
  scene.background = Hex(0x000000);
  scene.Add(FilledRect{{0, 0, 8, 6}, Hex(0xff0000)});                              // top-left
  scene.Add(FilledRect{{w - 8.0f, h - 6.0f, w * 1.0f, h * 1.0f}, Hex(0x0000ff)});  // bottom-right
  const std::filesystem::path dir = testing::TempDir("png");
  WritePng(dir / "frame.png", renderer.Render(scene));
  const Image png = ReadPng(dir / "frame.png");
  REQUIRE(png.width == w);
  REQUIRE(png.height == h);
  CHECK(testing::Near(png.At(0, 0), Hex(0xff0000)));
  CHECK(testing::Near(png.At(7, 5), Hex(0xff0000)));
  CHECK(testing::Near(png.At(8, 6), Hex(0x000000)));
  CHECK(testing::Near(png.At(w - 1, h - 1), Hex(0x0000ff)));
  CHECK(testing::Near(png.At(0, h - 1), Hex(0x000000)));
  CHECK(testing::Near(png.At(w - 1, 0), Hex(0x000000)));
  // Written atomically: only the file itself is in the directory.
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("edges are anti-aliased and coverage is exact", "[render][gl]") {
  const int w = 120, h = 100;
  OffscreenRenderer renderer(w, h);
  Scene scene;
  scene.width = w;
  scene.height = h;
  const float radius = 30.25f;
  scene.Add(Disk{{60.3f, 50.7f}, radius, Hex(0xffffff)});
  const Image& image = renderer.Render(scene);
  double covered = 0;
  int partial = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = image.Pixel(x, y)[0];
      covered += v / 255.0;
      partial += v > 8 && v < 247;
    }
  }
  CHECK(covered == Approx(3.14159265 * radius * radius).epsilon(0.01));
  CHECK(partial > 150);  // a grey fringe all round the ~190 px rim

  // A hairline keeps its coverage: 0.5 px wide draws half-intensity, not a 1 px full line.
  Scene line;
  line.width = w;
  line.height = h;
  line.Add(Polyline{{{10, 20.5f}, {110, 20.5f}}, 0.5f, Hex(0xffffff)});
  const Image& thin = renderer.Render(line);
  double column = 0;
  for (int y = 15; y < 26; ++y) column += thin.Pixel(60, y)[0] / 255.0;
  CHECK(column == Approx(0.5).margin(0.06));
}

TEST_CASE("text is drawn where it is anchored", "[render][gl][text]") {
  const int w = 300, h = 200;
  OffscreenRenderer renderer(w, h);
  const auto ink_box = [](const Image& image) {
    Rect box{1e9f, 1e9f, -1e9f, -1e9f};
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (image.Pixel(x, y)[0] > 128) {
          box = {std::min(box.x0, x * 1.0f), std::min(box.y0, y * 1.0f), std::max(box.x1, x + 1.0f),
                 std::max(box.y1, y + 1.0f)};
        }
      }
    }
    return box;
  };
  Scene scene;
  scene.width = w;
  scene.height = h;
  scene.Add(Text{"Hx", {100, 100}, 40, Hex(0xffffff)});
  Rect box = ink_box(renderer.Render(scene));
  CHECK(box.x0 >= 100);
  CHECK(box.x0 < 110);
  CHECK(box.y1 <= 101);                                // on the baseline, nothing below it
  CHECK(box.y0 == Approx(100 - 0.73 * 40).margin(3));  // DejaVu's cap height is 0.73 em
  const float width = box.Width();

  scene.items = {Text{"Hx", {200, 100}, 40, Hex(0xffffff), HAlign::kRight, VAlign::kTop}};
  box = ink_box(renderer.Render(scene));
  CHECK(box.x1 <= 200);
  CHECK(box.x1 > 190);
  CHECK(box.y0 > 100);  // hangs below a top anchor

  scene.items = {Text{"Hx", {100, 150}, 40, Hex(0xffffff), HAlign::kLeft, VAlign::kBaseline, true}};
  box = ink_box(renderer.Render(scene));
  CHECK(box.y1 <= 151);  // reads upwards from the anchor
  CHECK(box.Height() == Approx(width).margin(2));
  CHECK(box.x1 <= 101);  // the baseline is on the right, glyph tops face left
}

TEST_CASE("clipping keeps the map's contents inside the map", "[render][gl]") {
  const int w = 100, h = 80;
  OffscreenRenderer renderer(w, h);
  Scene scene;
  scene.width = w;
  scene.height = h;
  scene.Add(Clip{true, {20, 10, 60, 50}});
  scene.Add(Disk{{40, 30}, 200, Hex(0xffffff)});
  scene.Add(Clip{false, {}});
  const Image& image = renderer.Render(scene);
  CHECK(image.Pixel(19, 30)[0] == 0);
  CHECK(image.Pixel(20, 30)[0] == 255);
  CHECK(image.Pixel(59, 49)[0] == 255);
  CHECK(image.Pixel(60, 30)[0] == 0);
  CHECK(image.Pixel(40, 9)[0] == 0);
  CHECK(image.Pixel(40, 50)[0] == 0);
}

TEST_CASE("a full frame is never blank", "[render][gl]") {
  // Linking libGL before libOSMesa gives frames of zeros with no error; this would catch it.
  const int w = 640, h = 360;
  OffscreenRenderer renderer(w, h);
  FrameState state = MakeFrameState(testing::SmallScenario(), testing::SmallRecord(), 3);
  state.density = GaussianDensity(0, 0, 2, 50, 30, {50, 30}, 10);
  const Image& image = renderer.Render(BuildFrameScene(state, w, h));
  std::set<std::uint32_t> colours;
  long zero = 0;
  for (int y = 0; y < h; y += 2) {
    for (int x = 0; x < w; x += 2) {
      const std::uint8_t* p = image.Pixel(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      zero += p[0] == 0 && p[1] == 0 && p[2] == 0;
      CHECK(p[3] == 255);
    }
  }
  CHECK(colours.size() > 200);
  CHECK(zero < w * h / 4 / 10);
}

TEST_CASE("the paper's figures render", "[render][gl][figure]") {
  const sim::Scenario scenario = testing::SmallScenario();
  const sim::MissionRecord record = testing::SmallRecord();
  std::vector<FrameState> panels;
  for (int k : {1, 2, 3, 4}) panels.push_back(MakeFrameState(scenario, record, k));
  {
    const int w = 1600, h = 500;
    OffscreenRenderer renderer(w, h);
    const Image& image = renderer.Render(BuildTrajectoriesFigure(panels, "unit", w, h));
    // Each panel holds FoV rims (cyan, or green while detecting) somewhere in its quarter.
    for (int p = 0; p < 4; ++p) {
      int rim = 0;
      for (int y = 0; y < h; ++y) {
        for (int x = p * w / 4; x < (p + 1) * w / 4; ++x) {
          const std::uint8_t* px = image.Pixel(x, y);
          rim += px[1] > 150 && px[0] < 200;
        }
      }
      CHECK(rim > 20);
    }
  }
  {
    const int w = 900, h = 525;
    OffscreenRenderer renderer(w, h);
    const ControlHistory history = ControlHistoryOf(record, 0);
    const Image& image = renderer.Render(BuildControlsFigure(history, "u", w, h));
    const std::vector<Mapping> maps = ControlsFigureMappings(history, w, h);
    // u_x = 0.5 throughout: the curve's colour at u = 0.5 mid-way, nothing there at u = 0.
    const Point on = maps[0].ToPixel(0.5, 0.5);
    const Point off = maps[0].ToPixel(0.5, -0.6);
    CHECK(image.Pixel(static_cast<int>(on.x), static_cast<int>(on.y))[2] > 150);
    CHECK(image.Pixel(static_cast<int>(off.x), static_cast<int>(off.y))[2] < 80);
    // The +1 bound is a red dashed line across the plot.
    const int y1 = static_cast<int>(maps[1].ToPixel(0, 1.0).y);
    int red = 0;
    for (int x = static_cast<int>(maps[1].pixels().x0); x < maps[1].pixels().x1; ++x) {
      bool hit = false;
      for (int y = y1 - 1; y <= y1 + 1; ++y) {
        const std::uint8_t* px = image.Pixel(x, y);
        hit |= px[0] > 150 && px[1] < 120;
      }
      red += hit;
    }
    CHECK(red > maps[1].pixels().Width() * 0.3);
  }
}
