#pragma once
// Rendering options shared by `run --video/--frames` and `figure`: checked before any work
// (exit 2), then the frame loop that turns a mission record into an MP4 and/or PNG frames.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "trackcover/render/density_grid.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/planner.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::tools {

struct FrameSize {
  int width = 1280;
  int height = 720;
};

// "WxH" with 16 <= W, H <= 8192 (sim::limits); `even` adds libx264's need for even sizes.
FrameSize ParseFrameSize(const std::string& text, bool even);

// The pdf of the target's position at time t, or nothing to draw no heat map.
using DensitySource = std::function<std::optional<render::DensityGrid>(double)>;

// Throws UsageError for bad values, too many frames for the scenario's horizon (sim::limits,
// resources.hpp), an unwritable destination, an existing output (without force), a missing ffmpeg
// (naming its package) or a missing font, and for a video or frames folder at the path of
// another output: each other, the `out` folder or one of its `out_files`. Leaves nothing behind.
void CheckVideoRequest(const VideoRequest& request, const sim::Scenario& scenario,
                       const std::filesystem::path& out, const std::vector<std::string>& out_files);

// Renders frames f = 1..N at t = T0 + f / fps (render::FrameSteps), with the planner's
// intended paths and, if `density` is set, the pdf heat map. Shows progress on a terminal.
void RenderMissionVideo(const sim::Scenario& scenario, const sim::MissionRecord& record,
                        const sim::Planner& planner, const VideoRequest& request,
                        const DensitySource& density);

}  // namespace trackcover::tools
