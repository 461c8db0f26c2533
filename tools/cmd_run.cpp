// `trackcover run FILE`: one closed-loop mission against sampled target tracks, written to
// CSV tables and summary.json.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "render_cli.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/render/heatmap.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/mission_io.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::tools {
namespace {

// Steps between belief snapshots: every step a frame can show (a frame every 1 / (fps dt)
// steps), coarser when the snapshots would pass sim::limits::kMaxBeliefSnapshotBytes.
int BeliefStride(const sim::Scenario& scenario, const RunOptions& options) {
  const double frame_steps =
      std::max(1.0, std::floor(1.0 / (options.video.fps * scenario.time_step)));
  const int targets = options.targets > 0 ? options.targets : scenario.NumTargets();
  const double per_step = static_cast<double>(scenario.belief.particles) * targets *
                          static_cast<double>(sizeof(sim::Particle));
  const double budget_steps = std::max(1.0, sim::limits::kMaxBeliefSnapshotBytes / per_step);
  const double stride = std::max(frame_steps, std::ceil(scenario.NumSteps() / budget_steps));
  return static_cast<int>(std::min(stride, static_cast<double>(scenario.NumSteps())));
}

}  // namespace

void RunCommand(const RunOptions& options) {
  const sim::Scenario scenario = LoadScenarioWithOverrides(options.file, options.overrides);
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  planners::PreflightOptions preflight;
  preflight.world_steps = false;  // the mission evaluates nothing at the world's steps itself
  planners::CheckBeforeWork(registry, scenario, preflight);
  // Track m follows the scenario's target m mod NumTargets() (Scenario::TargetModelOf).
  const int targets = options.targets > 0 ? options.targets : scenario.NumTargets();
  CheckMissionTargets(scenario, targets, "--targets");
  const std::filesystem::path out = OutputFolder(options.out, OutputKind::kRun, scenario);
  // Refuse a non-empty directory before the mission, but create it only once there is a
  // complete record to write: a rejected or failed run leaves nothing behind.
  CheckOutputDirectory(out, options.force, "--out", sim::MissionOutputFiles());
  // Bad render options, and a video or frames where another output goes, exit 2 before it too.
  CheckVideoRequest(options.video, scenario, out, sim::MissionOutputFiles());
  // The plan is made in the mission's first step (the planner's Setup): its line comes first.
  PlanProgressLine plan_progress("plan " + scenario.name + " / " + scenario.planner.name);
  const planners::PlanningContext context(scenario, 1, plan_progress.Sink());
  std::unique_ptr<sim::Planner> planner = registry.Create(context);

  sim::MissionOptions mission_options;
  mission_options.num_targets = targets;
  // A video shows the beliefs learning: one snapshot per step the frames show, as far as
  // kMaxBeliefSnapshotBytes allows.
  if (options.video.Wanted()) mission_options.belief_stride = BeliefStride(scenario, options);
  ProgressBar progress("run " + scenario.name + " / " + scenario.planner.name);
  mission_options.on_step = [&](int done, int total) {
    plan_progress.Finish();
    progress.Update(done, total);
  };
  const sim::MissionRecord record =
      sim::RunMission(scenario, *planner, scenario.seed, mission_options);
  sim::MadeFolders made =
      PrepareOutputDirectory(out, options.force, "--out", sim::MissionOutputFiles());
  sim::WriteMissionOutputs(out, scenario, record);
  made.Keep();
  std::printf(
      "%s: %d steps, %zu detection events, first detection %s, %.3f s -> %s\n",
      record.planner.c_str(), static_cast<int>(record.controls.size()), record.detections.size(),
      record.first_detection_time ? (std::to_string(*record.first_detection_time) + " s").c_str()
                                  : "none",
      record.wall_seconds, out.c_str());
  if (options.video.Wanted()) {
    // The prior's heat map does not learn: with beliefs recorded the frames show those instead.
    const render::Heatmap heatmap(context.Coverage());
    DensitySource prior = [&heatmap](double t) { return heatmap.At(t); };
    RenderMissionVideo(scenario, record, *planner, options.video,
                       record.beliefs.empty() ? prior : DensitySource{});
    if (!options.video.video.empty()) std::printf("video -> %s\n", options.video.video.c_str());
    if (!options.video.frames.empty()) {
      std::printf("frames -> %s\n", options.video.frames.c_str());
    }
  }
}

}  // namespace trackcover::tools
