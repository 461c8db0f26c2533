#include "render_cli.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "cli_common.hpp"
#include "progress.hpp"
#include "trackcover/render/allocator_tuning.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/frame_timing.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/png_writer.hpp"
#include "trackcover/render/video_encoder.hpp"

namespace trackcover::tools {

namespace fs = std::filesystem;

FrameSize ParseFrameSize(const std::string& text, bool even) {
  FrameSize size;
  const auto x = text.find('x');
  const auto parse = [&](std::string_view part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size();
  };
  if (x == std::string::npos || !parse(std::string_view(text).substr(0, x), size.width) ||
      !parse(std::string_view(text).substr(x + 1), size.height)) {
    throw UsageError("--size expects WIDTHxHEIGHT (e.g. 1280x720), got '" + text + "'");
  }
  if (size.width < 16 || size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw UsageError("--size " + text + ": width and height must be within 16..8192");
  }
  if (even && (size.width % 2 != 0 || size.height % 2 != 0)) {
    throw UsageError("--size " + text +
                     ": an H.264 video needs an even width and height (libx264, yuv420p)");
  }
  return size;
}

void CheckWritableParent(const fs::path& path, const std::string& option) {
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    throw UsageError(option + " " + path.string() + ": directory " + parent.string() +
                     " does not exist");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " " + path.string() + ": directory " + parent.string() +
                     " is not writable");
  }
}

void CheckCreatableDirectory(const fs::path& dir, const std::string& option) {
  // Directories are made with their parents (as --out is): the nearest existing ancestor
  // must be a writable directory.
  fs::path existing = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw UsageError(option + " " + dir.string() + ": " + existing.string() +
                     " is not a directory");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + " " + dir.string() + ": " + existing.string() + " is not writable");
  }
}

void CheckVideoRequest(const VideoRequest& request) {
  if (!request.Wanted()) return;
  if (!(request.fps > 0) || !std::isfinite(request.fps) || request.fps > 1000) {
    throw UsageError("--fps must be within (0, 1000], got " + std::to_string(request.fps));
  }
  ParseFrameSize(request.size, !request.video.empty());
  if (!request.video.empty()) {
    const fs::path video(request.video);
    if (fs::is_directory(video)) throw UsageError("--video " + request.video + " is a directory");
    if (fs::exists(video) && !request.force) {
      throw UsageError("--video " + request.video +
                       " already exists (another run's?); choose a new name or pass --force");
    }
    CheckWritableParent(fs::absolute(video), "--video");
    try {
      render::CheckFfmpegAvailable();
    } catch (const render::MissingDependencyError& e) {
      throw UsageError(e.what());
    }
  }
  if (!request.frames.empty()) {
    const fs::path dir(request.frames);
    if (fs::exists(dir)) {
      if (!fs::is_directory(dir)) throw UsageError("--frames " + request.frames + " is a file");
      if (!fs::is_empty(dir) && !request.force) {
        throw UsageError("--frames directory " + request.frames +
                         " already holds files (another run's?); choose a new one or pass "
                         "--force");
      }
      if (::access(dir.c_str(), W_OK | X_OK) != 0) {
        throw UsageError("--frames directory " + request.frames + " is not writable");
      }
    } else {
      CheckCreatableDirectory(dir, "--frames");
    }
  }
  try {
    render::CheckFontAvailable();
  } catch (const render::MissingDependencyError& e) {
    throw UsageError(e.what());
  }
}

void RenderMissionVideo(const sim::Scenario& scenario, const sim::MissionRecord& record,
                        const sim::Planner& planner, const VideoRequest& request,
                        const DensitySource& density) {
  const bool video = !request.video.empty();
  const FrameSize size = ParseFrameSize(request.size, video);
  render::TuneAllocatorForRendering();
  render::OffscreenRenderer renderer(size.width, size.height);

  render::FrameExtras extras;
  for (int i = 0; i < scenario.NumSensors(); ++i)
    extras.planned_paths.push_back(planner.PlannedPath(i));

  std::optional<render::VideoEncoder> encoder;
  if (video) {
    render::VideoOptions options;
    options.width = size.width;
    options.height = size.height;
    options.fps = request.fps;
    encoder.emplace(request.video, options);
  }
  if (!request.frames.empty()) PrepareOutputDirectory(request.frames, request.force);

  const std::vector<int> steps =
      render::FrameSteps(scenario.t0, scenario.tf, scenario.time_step, request.fps);
  ProgressBar progress("render " + scenario.name + " / " + record.planner);
  int density_step = -1;
  std::optional<render::DensityGrid> pdf;
  for (std::size_t f = 0; f < steps.size(); ++f) {
    const int k = steps[f];
    if (density && k != density_step) {  // consecutive frames often show the same step
      pdf =
          density(k < static_cast<int>(record.times.size()) ? record.times[k] : scenario.TimeAt(k));
      density_step = k;
    }
    extras.density = pdf;
    const render::FrameState state = render::MakeFrameState(scenario, record, k, extras);
    const render::Image& image =
        renderer.Render(render::BuildFrameScene(state, size.width, size.height));
    if (encoder) encoder->AddFrame(image);
    if (!request.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", f + 1);
      render::WritePng(fs::path(request.frames) / name, image);
    }
    progress.Update(static_cast<long>(f + 1), static_cast<long>(steps.size()));
  }
  if (encoder) encoder->Finish();
}

}  // namespace trackcover::tools
