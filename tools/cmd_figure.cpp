// `trackcover figure FILE`: the paper's still figures for one mission, as PNG and as data:
// trajectories.png (Fig. 4/5: trajectories, FoVs and the target pdf at t = 1/4, 1/2, 3/4 and
// all of the horizon, side by side) with trajectories.csv and panels.csv, and controls.png
// (Fig. 6: one sensor's u_x, u_y with the +-1 bounds) with controls.csv.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "render_cli.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/planners/registry.hpp"
#include "trackcover/render/allocator_tuning.hpp"
#include "trackcover/render/figure_scenes.hpp"
#include "trackcover/render/frame_timing.hpp"
#include "trackcover/render/heatmap.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/png_writer.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/output_files.hpp"

namespace trackcover::tools {
namespace {

// What `figure` writes into its folder.
const std::vector<std::string> kFigureFiles = {"trajectories.csv", "panels.csv", "controls.csv",
                                               "trajectories.png", "controls.png"};

}  // namespace

void RunCommand(const FigureOptions& options) {
  const sim::Scenario scenario = LoadScenarioWithOverrides(options.file, options.overrides);
  if (options.sensor < 0 || options.sensor >= scenario.NumSensors()) {
    throw UsageError("--sensor " + std::to_string(options.sensor) + ": the scenario has " +
                     std::to_string(scenario.NumSensors()) + " sensors (0.." +
                     std::to_string(scenario.NumSensors() - 1) + ")");
  }
  const planners::PlannerRegistry registry = planners::BuiltinPlanners();
  planners::PreflightOptions preflight;
  preflight.world_steps = false;  // as `run`: the figures need only the mission
  planners::CheckBeforeWork(registry, scenario, preflight);
  const std::filesystem::path out = OutputFolder(options.out, OutputKind::kFigure, scenario);
  CheckOutputDirectory(out, options.force, "--out", kFigureFiles);
  try {
    render::CheckFontAvailable();
  } catch (const render::MissingDependencyError& e) {
    throw UsageError(e.what());
  }
  const planners::PlanningContext context(scenario);
  std::unique_ptr<sim::Planner> planner = registry.Create(context);

  sim::MissionOptions mission_options;
  ProgressBar progress("figure " + scenario.name + " / " + scenario.planner.name);
  mission_options.on_step = [&progress](int done, int total) { progress.Update(done, total); };
  const sim::MissionRecord record =
      sim::RunMission(scenario, *planner, scenario.seed, mission_options);

  // Fig. 4/5: four instants; the pdf of each, no planned paths (the trails are the point),
  // the sensor of controls.png ringed.
  const render::Heatmap heatmap(context.Coverage());
  std::vector<render::FrameState> panels;
  std::string instants = "panel,step,time\n";
  for (double q : {0.25, 0.5, 0.75, 1.0}) {
    const int k = render::StepAtFraction(scenario.t0, scenario.tf, scenario.time_step, q);
    instants += std::to_string(panels.size() + 1) + "," + std::to_string(k) + "," +
                sim::FormatNumber(record.times.at(k), "panels.csv time") + "\n";
    render::FrameExtras extras;
    extras.density = heatmap.At(record.times.at(k));
    panels.push_back(render::MakeFrameState(scenario, record, k, std::move(extras)));
    panels.back().vehicles.at(options.sensor).highlighted = true;  // Fig. 5's red arrow
  }
  render::TuneAllocatorForRendering();
  const int width = options.width + options.width % 2;
  const int height =
      render::SuggestedTrajectoriesHeight(width, static_cast<int>(panels.size()), scenario.region);
  const std::string who = scenario.name + "  \xc2\xb7  planner " + record.planner +
                          "  \xc2\xb7  seed " + std::to_string(scenario.seed);
  // The figures as data: every vehicle's trajectory (panel p shows steps 0..step_p), the
  // panels' instants and every vehicle's controls (controls.png shows --sensor's).
  std::vector<std::vector<Eigen::Vector2d>> positions;
  for (const auto& row : record.vehicle_states) {
    positions.emplace_back();
    for (const Eigen::VectorXd& state : row) positions.back().push_back(state.head<2>());
  }
  // Built before anything is written: a non-finite value writes nothing.
  const std::string trajectories_csv = sim::BuildOutput(out / "trajectories.csv", [&] {
    return sim::PerStepTableCsv("step,time,vehicle,x,y", record.times, positions);
  });
  const std::string controls_csv = sim::BuildOutput(out / "controls.csv", [&] {
    return sim::PerStepTableCsv("step,time,vehicle,ux,uy", record.times, record.controls);
  });
  sim::MadeFolders made = PrepareOutputDirectory(
      out, options.force, "--out",
      {"trajectories.csv", "panels.csv", "controls.csv", "trajectories.png", "controls.png"});
  sim::WriteFileAtomically(out / "trajectories.csv", trajectories_csv);
  sim::WriteFileAtomically(out / "panels.csv", instants);
  sim::WriteFileAtomically(out / "controls.csv", controls_csv);
  {
    render::OffscreenRenderer renderer(width, height);
    const render::Scene scene = render::BuildTrajectoriesFigure(
        panels, who + ":  sensor trajectories, FoVs and the target pdf", width, height);
    render::WritePng(out / "trajectories.png", renderer.Render(scene), render::PngOptions::Small());
  }
  {
    const int w = 1400, h = 800;
    render::OffscreenRenderer renderer(w, h);
    const render::Scene scene = render::BuildControlsFigure(
        render::ControlHistoryOf(record, options.sensor),
        who + ":  control histories of sensor " + std::to_string(options.sensor), w, h);
    render::WritePng(out / "controls.png", renderer.Render(scene), render::PngOptions::Small());
  }
  made.Keep();
  std::printf("%s: trajectories.png (%dx%d), controls.png (sensor %d) and their data -> %s\n",
              record.planner.c_str(), width, height, options.sensor, out.c_str());
}

}  // namespace trackcover::tools
