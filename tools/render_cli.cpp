#include "render_cli.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "cli_common.hpp"
#include "progress.hpp"
#include "staged_directory.hpp"
#include "trackcover/render/allocator_tuning.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/frame_timing.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/png_writer.hpp"
#include "trackcover/render/video_encoder.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/resources.hpp"
#include "trackcover/sim/temporaries.hpp"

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
  namespace limits = sim::limits;
  if (size.width < limits::kMinFrameSide || size.height < limits::kMinFrameSide ||
      size.width > limits::kMaxFrameSide || size.height > limits::kMaxFrameSide) {
    throw UsageError("--size " + text + ": width and height must be within " +
                     std::to_string(limits::kMinFrameSide) + ".." +
                     std::to_string(limits::kMaxFrameSide));
  }
  if (even && (size.width % 2 != 0 || size.height % 2 != 0)) {
    throw UsageError("--size " + text +
                     ": an H.264 video needs an even width and height (libx264, yuv420p)");
  }
  return size;
}

namespace {

// One path for comparisons: absolute, its existing part resolved (symlinks, "..").
fs::path Identity(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) return path.lexically_normal();
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : canonical;
}

// Distinct outputs take distinct paths: the video, the frames' folder, the --out folder and
// each file the command writes there. A new frame set also replaces the frame_* entries of
// its folder, so no other output may be one of them.
void CheckDistinctOutputs(const VideoRequest& request, const fs::path& out,
                          const std::vector<std::string>& out_files) {
  struct Output {
    std::string what;
    fs::path path;
  };
  std::vector<Output> taken = {{"the --out directory " + out.string(), Identity(out)}};
  for (const std::string& name : out_files) {
    taken.push_back({"--out's " + name, Identity(out / name)});
  }
  const auto claim = [&taken](const std::string& option, const std::string& value) {
    const fs::path path = Identity(value);
    for (const Output& other : taken) {
      if (path == other.path) {
        throw UsageError(option + " " + value + " is " + other.what +
                         ": give each output its own path");
      }
    }
  };
  if (!request.frames.empty()) {
    claim("--frames", request.frames);
    taken.push_back({"the --frames directory", Identity(request.frames)});
  }
  if (!request.video.empty()) claim("--video", request.video);
  if (request.frames.empty()) return;
  const fs::path frames = Identity(request.frames);
  const auto inside_frames = [&frames](const fs::path& path) {
    return path.parent_path() == frames && path.filename().string().rfind("frame_", 0) == 0;
  };
  if (!request.video.empty() && inside_frames(Identity(request.video))) {
    throw UsageError("--video " + request.video + " is a frame_* entry of --frames " +
                     request.frames + ", which a new set of frames replaces: choose another name");
  }
  if (inside_frames(Identity(out))) {
    throw UsageError("--out " + out.string() + " is a frame_* entry of --frames " + request.frames +
                     ", which a new set of frames replaces: choose another name");
  }
}

}  // namespace

void CheckVideoRequest(const VideoRequest& request, const sim::Scenario& scenario,
                       const fs::path& out, const std::vector<std::string>& out_files) {
  if (!request.Wanted()) return;
  CheckDistinctOutputs(request, out, out_files);
  if (!(request.fps > 0) || !std::isfinite(request.fps) || request.fps > sim::limits::kMaxFps) {
    throw UsageError("--fps must be within (0, " + std::to_string(sim::limits::kMaxFps) +
                     "], got " + std::to_string(request.fps));
  }
  const FrameSize size = ParseFrameSize(request.size, !request.video.empty());
  // The frame count FrameSteps gives, computed without building the list.
  const double frames = std::floor((scenario.tf - scenario.t0) * request.fps + 1e-9);
  const std::string horizon = sim::FormatNumber(scenario.tf - scenario.t0);
  if (frames < 1) {
    throw UsageError("--fps " + sim::FormatNumber(request.fps) + " gives no frame over the " +
                     horizon + " s horizon: raise --fps to at least " +
                     sim::FormatNumber(1.0 / (scenario.tf - scenario.t0)));
  }
  if (frames * size.width * size.height > sim::limits::kMaxRenderPixels) {
    throw UsageError("--fps " + sim::FormatNumber(request.fps) + " and --size " + request.size +
                     " give " + sim::DescribeCount(frames) + " frames over the " + horizon +
                     " s horizon, " + sim::DescribeCount(frames * size.width * size.height) +
                     " pixels to draw, more than the limit of " +
                     sim::DescribeCount(sim::limits::kMaxRenderPixels) + ": lower --fps or --size");
  }
  if (!request.frames.empty() && frames > sim::limits::kMaxPngFrames) {
    throw UsageError("--frames: --fps " + sim::FormatNumber(request.fps) + " gives " +
                     sim::DescribeCount(frames) + " PNG files, more than the limit of " +
                     sim::DescribeCount(sim::limits::kMaxPngFrames) + ": lower --fps");
  }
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
    CheckOutputDirectory(request.frames, request.force, "--frames", {"frame_000001.png"});
    CheckCreatableDirectory(request.frames, "--frames");  // the staged folder beside it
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

  // The partial MP4 or frames of a run that was killed (its process gone; any with --force).
  if (video) sim::RemoveStaleStaging(request.video, request.force);
  if (!request.frames.empty()) sim::RemoveStaleStaging(request.frames, request.force);
  std::optional<render::VideoEncoder> encoder;
  if (video) {
    render::VideoOptions options;
    options.width = size.width;
    options.height = size.height;
    options.fps = request.fps;
    encoder.emplace(request.video, options);
  }
  std::optional<StagedDirectory> frames;
  if (!request.frames.empty()) {
    CheckOutputDirectory(request.frames, request.force, "--frames");
    frames.emplace(request.frames);
  }

  const std::vector<int> steps =
      render::FrameSteps(scenario.t0, scenario.tf, scenario.time_step, request.fps);
  ProgressBar progress("render " + scenario.name + " / " + record.planner);
  int density_step = -1;
  std::optional<render::DensityGrid> pdf;
  for (std::size_t f = 0; f < steps.size(); ++f) {
    sim::CheckInterrupted();  // SIGINT/SIGTERM: the encoder and the staging clean up as it unwinds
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
    if (frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu.png", f + 1);
      render::WritePng(frames->path() / name, image);
    }
    progress.Update(static_cast<long>(f + 1), static_cast<long>(steps.size()));
  }
  if (encoder) encoder->Finish();
  if (frames) frames->Publish("frame_");
}

}  // namespace trackcover::tools
