// `trackcover run FILE`: one closed-loop mission against sampled target tracks, written to
// CSV tables and summary.json.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "heatmap.hpp"
#include "progress.hpp"
#include "render_cli.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/mission_io.hpp"

namespace trackcover::tools {

void AddRunCommand(CLI::App& app) {
  struct Options {
    std::string file;
    ScenarioOverrides overrides;
    std::string out;
    int targets = 1;
    bool force = false;
    VideoRequest video;
  };
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Fly one closed-loop mission and write its record");
  cmd->add_option("FILE", options->file, "scenario YAML file")->required();
  cmd->add_option("--planner", options->overrides.planner, "planner name (overrides the file)");
  cmd->add_option("--param", options->overrides.params,
                  "planner parameter KEY=VALUE (repeatable; overrides the file)");
  cmd->add_option("--seed", options->overrides.seed,
                  "seed of initial positions, target tracks and planner randomness");
  cmd->add_option("--out", options->out,
                  "output directory (default out/<scenario>_<planner>_seed<S>)");
  cmd->add_option("--targets", options->targets, "number of sampled target tracks")
      ->check(CLI::Range(1, 1000000));
  cmd->add_flag("--force", options->force, "allow an output directory that already holds files");
  cmd->add_option("--video", options->video.video, "also render the mission to this H.264 MP4");
  cmd->add_option("--frames", options->video.frames, "also write every frame as PNG into DIR");
  cmd->add_option("--fps", options->video.fps, "frames per second of --video/--frames (30)");
  cmd->add_option("--size", options->video.size, "frame size WIDTHxHEIGHT (1280x720)");
  cmd->callback([options, cmd] {
    const sim::Scenario scenario = LoadScenarioWithOverrides(options->file, options->overrides);
    options->video.force = options->force;
    if (!options->video.Wanted() && (cmd->count("--fps") > 0 || cmd->count("--size") > 0)) {
      throw UsageError("--fps and --size need --video or --frames");
    }
    CheckVideoRequest(options->video, scenario);  // bad render options exit 2 before the mission
    CheckMissionTargets(scenario, options->targets, "--targets");
    const planners::PlannerRegistry registry = planners::BuiltinPlanners();
    const planners::PlanningContext context(scenario);
    std::unique_ptr<sim::Planner> planner = registry.Create(context);
    const std::filesystem::path out =
        options->out.empty()
            ? std::filesystem::path("out") / (scenario.name + "_" + scenario.planner.name +
                                              "_seed" + std::to_string(scenario.seed))
            : std::filesystem::path(options->out);
    // Refuse a non-empty directory before the mission, but create it only once there is a
    // complete record to write: a rejected or failed run leaves nothing behind.
    CheckOutputDirectory(out, options->force, "--out");

    sim::MissionOptions mission_options;
    mission_options.num_targets = options->targets;
    ProgressBar progress("run " + scenario.name + " / " + scenario.planner.name);
    mission_options.on_step = [&progress](int done, int total) { progress.Update(done, total); };
    const sim::MissionRecord record =
        sim::RunMission(scenario, *planner, scenario.seed, mission_options);
    PrepareOutputDirectory(out, options->force);
    sim::WriteMissionOutputs(out, scenario, record);
    std::printf(
        "%s: %d steps, %zu detection events, first detection %s, %.3f s -> %s\n",
        record.planner.c_str(), static_cast<int>(record.controls.size()), record.detections.size(),
        record.first_detection_time ? (std::to_string(*record.first_detection_time) + " s").c_str()
                                    : "none",
        record.wall_seconds, out.c_str());
    if (options->video.Wanted()) {
      const Heatmap heatmap(context.Coverage());
      RenderMissionVideo(scenario, record, *planner, options->video,
                         [&heatmap](double t) { return heatmap.At(t); });
      if (!options->video.video.empty()) std::printf("video -> %s\n", options->video.video.c_str());
      if (!options->video.frames.empty()) {
        std::printf("frames -> %s\n", options->video.frames.c_str());
      }
    }
  });
}

}  // namespace trackcover::tools
