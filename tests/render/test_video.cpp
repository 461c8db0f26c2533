// MP4 through ffmpeg: N frames probe as h264 with N frames; failures leave nothing behind and
// say why; a missing ffmpeg names the package.
#include <unistd.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "render_test_support.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/video_encoder.hpp"

using namespace trackcover::render;
using Catch::Matchers::Contains;

namespace {

std::string Run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  REQUIRE(pipe);
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) out += buffer.data();
  return out;
}

Scene MovingMarker(int w, int h, int frame) {
  Scene scene;
  scene.width = w;
  scene.height = h;
  scene.background = Hex(0x202020);
  scene.Add(Disk{{10.0f + 8.0f * frame, h / 2.0f}, 6.0f, Hex(0xffcc00)});
  return scene;
}

}  // namespace

TEST_CASE("an MP4 of N frames probes as h264 with N frames", "[render][video]") {
  const int w = 160, h = 120, n = 12;
  const std::filesystem::path dir = testing::TempDir("ok");
  OffscreenRenderer renderer(w, h);
  VideoOptions options;
  options.width = w;
  options.height = h;
  options.fps = 10;
  VideoEncoder encoder(dir / "out.mp4", options);
  for (int f = 0; f < n; ++f) encoder.AddFrame(renderer.Render(MovingMarker(w, h, f)));
  CHECK_FALSE(std::filesystem::exists(dir / "out.mp4"));  // not before ffmpeg succeeded
  encoder.Finish();
  REQUIRE(std::filesystem::exists(dir / "out.mp4"));
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);  // no temp left
  const std::string probe =
      Run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
          (dir / "out.mp4").string() + "'");
  CHECK(probe == "h264,160,120,12\n");
  std::filesystem::remove_all(dir);
}

TEST_CASE("ffmpeg's own error is reported and nothing is left", "[render][video]") {
  const std::filesystem::path dir = testing::TempDir("fail");
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  options.codec = "no_such_encoder";
  CHECK_THROWS_WITH(
      [&] {
        OffscreenRenderer renderer(64, 48);
        VideoEncoder encoder(dir / "out.mp4", options);
        for (int f = 0; f < 50; ++f) encoder.AddFrame(renderer.Render(MovingMarker(64, 48, f)));
        encoder.Finish();
      }(),
      Contains("ffmpeg failed") && Contains("no_such_encoder"));
  CHECK(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad video options and a missing ffmpeg are refused up front", "[render][video]") {
  const std::filesystem::path dir = testing::TempDir("bad");
  VideoOptions odd;
  odd.width = 65;
  odd.height = 48;
  CHECK_THROWS_AS(VideoEncoder(dir / "a.mp4", odd), std::invalid_argument);
  VideoOptions slow;
  slow.fps = 0;
  CHECK_THROWS_AS(VideoEncoder(dir / "a.mp4", slow), std::invalid_argument);
  VideoOptions missing;
  missing.ffmpeg = "/nonexistent/ffmpeg";
  CHECK_THROWS_WITH(VideoEncoder(dir / "a.mp4", missing), Contains("Debian package ffmpeg"));
  CHECK_THROWS_AS(CheckFfmpegAvailable("no-such-ffmpeg-binary"), MissingDependencyError);
  CHECK_FALSE(FindExecutable("ffmpeg").empty());
  CHECK(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a missing font names its package", "[render][text]") {
  CHECK_THROWS_WITH(OffscreenRenderer(32, 32, "/nonexistent/font.ttf"),
                    Contains("fonts-dejavu-core"));
  CHECK_NOTHROW(CheckFontAvailable());
}
