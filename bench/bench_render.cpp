// Off-screen rendering throughput at 1280x720 on a paper_fig5 frame (20 sensors with FoVs,
// trails and planned paths, the target's track, the real pdf heat map, text): scene building,
// OSMesa drawing + glReadPixels, and the PNG encoding of --frames.
// Run: build/bin/bench_render   (one core: LP_NUM_THREADS=0 taskset -c 0 build/bin/bench_render)
#include <benchmark/benchmark.h>

#include "trackcover/planners/registry.hpp"
#include "trackcover/render/allocator_tuning.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/render/png_writer.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/scenario_loader.hpp"

using namespace trackcover;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

// The 25 s frame of the default mission, built once.
const render::FrameState& Fig5Frame() {
  static const render::FrameState state = [] {
    const sim::Scenario scenario =
        sim::LoadScenarioFile(TRACKCOVER_SOURCE_DIR "/scenarios/paper_fig5.yaml");
    const planners::PlanningContext context(scenario);
    std::unique_ptr<sim::Planner> planner = planners::BuiltinPlanners().Create(context);
    const sim::MissionRecord record = sim::RunMission(scenario, *planner, scenario.seed);
    const int k = scenario.NumSteps() / 2;
    render::FrameExtras extras;
    for (int i = 0; i < scenario.NumSensors(); ++i) {
      extras.planned_paths.push_back(planner->PlannedPath(i));
    }
    const sim::DensityGrid pdf = context.Coverage().MarginalDensity(record.times[k]);
    render::DensityGrid grid{pdf.grid.x0 + (pdf.ix0 - 0.5) * pdf.grid.cell,
                             pdf.grid.y0 + (pdf.iy0 - 0.5) * pdf.grid.cell,
                             pdf.grid.cell,
                             pdf.nx,
                             pdf.ny,
                             {}};
    for (double v : pdf.values) grid.values.push_back(static_cast<float>(std::max(v, 0.0)));
    extras.density = std::move(grid);
    return render::MakeFrameState(scenario, record, k, std::move(extras));
  }();
  return state;
}

void BM_BuildScene(benchmark::State& state) {
  const render::FrameState& frame = Fig5Frame();
  for (auto _ : state) {
    render::Scene scene = render::BuildFrameScene(frame, kWidth, kHeight);
    benchmark::DoNotOptimize(scene.items.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond);

// What --video does per frame before handing the pixels to ffmpeg.
void BM_BuildRenderReadback(benchmark::State& state) {
  const render::FrameState& frame = Fig5Frame();
  render::OffscreenRenderer renderer(kWidth, kHeight);
  for (auto _ : state) {
    const render::Image& image = renderer.Render(render::BuildFrameScene(frame, kWidth, kHeight));
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(renderer.GlRendererName());
}
BENCHMARK(BM_BuildRenderReadback)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderReadback(benchmark::State& state) {
  const render::Scene scene = render::BuildFrameScene(Fig5Frame(), kWidth, kHeight);
  render::OffscreenRenderer renderer(kWidth, kHeight);
  for (auto _ : state) {
    const render::Image& image = renderer.Render(scene);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EncodePngFast(benchmark::State& state) {
  render::OffscreenRenderer renderer(kWidth, kHeight);
  const render::Image image =
      renderer.Render(render::BuildFrameScene(Fig5Frame(), kWidth, kHeight));
  for (auto _ : state) benchmark::DoNotOptimize(render::EncodePng(image).size());
}
BENCHMARK(BM_EncodePngFast)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  render::TuneAllocatorForRendering();  // as the trackcover executable does
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
