// Planning (tc.plan), closed-loop missions (tc.run) and off-screen frames (tc.render_frame).
#include <chrono>
#include <memory>

#include "bindings.hpp"
#include "trackcover/eval/plan_report.hpp"
#include "trackcover/planners/evaluation.hpp"
#include "trackcover/planners/preflight.hpp"
#include "trackcover/render/frame_scene.hpp"
#include "trackcover/render/frame_state.hpp"
#include "trackcover/render/heatmap.hpp"
#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/sim/mission.hpp"
#include "trackcover/sim/mission_io.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/resources.hpp"

namespace trackcover::python {
namespace {

struct PlanResult {
  sim::Scenario scenario;
  planners::FlownPlan flown;
  std::string report_json;
};

// A mission's record with what rendering it needs (the planner's intended paths).
struct Mission {
  sim::Scenario scenario;
  sim::MissionRecord record;
  std::vector<std::vector<Eigen::Vector2d>> planned_paths;
};

py::object Json(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

PlanResult Plan(const sim::Scenario& base, const std::string& planner,
                std::optional<std::uint64_t> seed, const py::dict& params, int threads,
                const py::list& python_planners) {
  PlanResult result;
  result.scenario = WithPlanner(base, planner, seed, params);
  const planners::PlannerRegistry registry = MakeRegistry(python_planners);
  planners::PreflightOptions preflight;
  preflight.threads = threads;
  preflight.threads_option = "threads";
  planners::CheckBeforeWork(registry, result.scenario, preflight);
  py::gil_scoped_release release;
  const auto start = std::chrono::steady_clock::now();
  const planners::PlanningContext context(result.scenario, threads);
  std::unique_ptr<sim::Planner> made = registry.Create(context);
  result.flown = planners::FlyPlan(context, *made, result.scenario);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.report_json =
      eval::PlanJson(result.scenario, result.flown, context.PrecomputeSeconds(), wall);
  return result;
}

std::shared_ptr<Mission> Run(const sim::Scenario& base, const std::optional<std::string>& planner,
                             std::optional<std::uint64_t> seed, std::optional<int> asked,
                             const py::dict& params, const py::list& python_planners) {
  if (asked && *asked < 0) throw sim::InputError("targets must be >= 0");
  auto mission = std::make_shared<Mission>();
  mission->scenario = WithPlanner(base, planner.value_or(base.planner.name), seed, params);
  // None: the scenario's targets; track m follows target m mod their number.
  const int targets = asked.value_or(mission->scenario.NumTargets());
  const sim::ResourceEstimate estimate = sim::EstimateResources(mission->scenario, targets);
  if (!(estimate.mission_bytes + estimate.belief_bytes <= sim::limits::kMemoryBytes)) {
    throw sim::InputError("targets = " + std::to_string(targets) + ": the mission record needs " +
                          sim::DescribeBytes(estimate.mission_bytes) + ", more than the limit of " +
                          sim::DescribeBytes(sim::limits::kMemoryBytes));
  }
  const planners::PlannerRegistry registry = MakeRegistry(python_planners);
  planners::CheckBeforeWork(registry, mission->scenario);
  py::gil_scoped_release release;
  const planners::PlanningContext context(mission->scenario);
  std::unique_ptr<sim::Planner> made = registry.Create(context);
  sim::MissionOptions options;
  options.num_targets = targets;
  mission->record = sim::RunMission(mission->scenario, *made, mission->scenario.seed, options);
  for (int i = 0; i < mission->scenario.NumSensors(); ++i) {
    mission->planned_paths.push_back(made->PlannedPath(i));
  }
  return mission;
}

py::array_t<std::uint8_t> RenderFrame(const Mission& mission, int step, int width, int height,
                                      bool density) {
  namespace limits = sim::limits;
  if (width < limits::kMinFrameSide || height < limits::kMinFrameSide ||
      width > limits::kMaxFrameSide || height > limits::kMaxFrameSide) {
    throw sim::InputError("width and height must be within " +
                          std::to_string(limits::kMinFrameSide) + ".." +
                          std::to_string(limits::kMaxFrameSide));
  }
  const int last = static_cast<int>(mission.record.times.size()) - 1;
  if (step < 0 || step > last) {
    throw sim::InputError("step must be within 0.." + std::to_string(last));
  }
  render::Image image;
  {
    py::gil_scoped_release release;
    render::FrameExtras extras;
    extras.planned_paths = mission.planned_paths;
    if (density) {
      extras.density = render::Heatmap(sim::CoverageModel::Build(mission.scenario))
                           .At(mission.record.times[step]);
    }
    const render::FrameState state =
        render::MakeFrameState(mission.scenario, mission.record, step, std::move(extras));
    render::OffscreenRenderer renderer(width, height);
    image = renderer.Render(render::BuildFrameScene(state, width, height));
  }
  py::array_t<std::uint8_t> rgb(
      {static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width), py::ssize_t{3}});
  auto o = rgb.mutable_unchecked<3>();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      for (int c = 0; c < 3; ++c) o(y, x, c) = p[c];
    }
  }
  return rgb;
}

py::dict EventTable(const std::vector<sim::DetectionEvent>& events) {
  const py::ssize_t n = static_cast<py::ssize_t>(events.size());
  py::array_t<int> step(n), sensor(n), target(n);
  py::array_t<double> time(n);
  for (py::ssize_t j = 0; j < n; ++j) {
    step.mutable_at(j) = events[j].step;
    time.mutable_at(j) = events[j].time;
    sensor.mutable_at(j) = events[j].sensor;
    target.mutable_at(j) = events[j].target;
  }
  py::dict d;
  d["step"] = step;
  d["time"] = time;
  d["sensor"] = sensor;
  d["target"] = target;
  return d;
}

py::dict ContactTable(const std::vector<sim::ContactEvent>& events) {
  const py::ssize_t n = static_cast<py::ssize_t>(events.size());
  py::array_t<int> step(n), vehicle(n), other(n);
  py::array_t<double> time(n);
  for (py::ssize_t j = 0; j < n; ++j) {
    step.mutable_at(j) = events[j].step;
    time.mutable_at(j) = events[j].time;
    vehicle.mutable_at(j) = events[j].vehicle;
    other.mutable_at(j) = events[j].other;  // -1: the region's wall
  }
  py::dict d;
  d["step"] = step;
  d["time"] = time;
  d["vehicle"] = vehicle;
  d["other"] = other;
  return d;
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<PlanResult>(m, "PlanResult", "A plan flown from the initial positions, no target.")
      .def_property_readonly("objective", [](const PlanResult& r) { return r.flown.objective; })
      .def_property_readonly(
          "times",
          [](const PlanResult& r) {
            py::array_t<double> t(static_cast<py::ssize_t>(r.flown.times.size()));
            for (std::size_t k = 0; k < r.flown.times.size(); ++k)
              t.mutable_at(k) = r.flown.times[k];
            return t;
          })
      .def_property_readonly("states",
                             [](const PlanResult& r) { return PointTable(r.flown.positions); })
      .def_property_readonly("controls",
                             [](const PlanResult& r) { return PointTable(r.flown.controls); })
      .def_property_readonly(
          "pd",
          [](const PlanResult& r) {
            py::array_t<double> pd(static_cast<py::ssize_t>(r.flown.pd_sum.size()));
            for (std::size_t k = 0; k < r.flown.pd_sum.size(); ++k)
              pd.mutable_at(k) = r.flown.pd_sum[k];
            return pd;
          })
      .def_property_readonly("report", [](const PlanResult& r) { return Json(r.report_json); })
      .def_property_readonly("scenario", [](const PlanResult& r) { return r.scenario; });

  py::class_<Mission, std::shared_ptr<Mission>>(m, "Mission",
                                                "One closed-loop mission's record, as arrays.")
      .def_property_readonly("scenario", [](const Mission& r) { return r.scenario; })
      .def_property_readonly(
          "times",
          [](const Mission& r) {
            py::array_t<double> t(static_cast<py::ssize_t>(r.record.times.size()));
            for (std::size_t k = 0; k < r.record.times.size(); ++k)
              t.mutable_at(k) = r.record.times[k];
            return t;
          })
      .def_property_readonly(
          "trajectories", [](const Mission& r) { return PositionTable(r.record.vehicle_states); })
      .def_property_readonly("controls",
                             [](const Mission& r) { return PointTable(r.record.controls); })
      .def_property_readonly("targets",
                             [](const Mission& r) { return PointTable(r.record.target_positions); })
      .def_property_readonly("detections",
                             [](const Mission& r) { return EventTable(r.record.detections); })
      .def_property_readonly("contacts",
                             [](const Mission& r) { return ContactTable(r.record.contacts); })
      .def_property_readonly("first_detection_time",
                             [](const Mission& r) { return r.record.first_detection_time; })
      .def_property_readonly("summary", [](const Mission& r) {
        return Json(sim::MissionSummaryJson(r.scenario, r.record));
      });

  m.def("_plan", &Plan, py::arg("scenario"), py::arg("planner"), py::arg("seed"), py::arg("params"),
        py::arg("threads"), py::arg("python_planners"));
  m.def("_run", &Run, py::arg("scenario"), py::arg("planner"), py::arg("seed"), py::arg("targets"),
        py::arg("params"), py::arg("python_planners"));
  m.def("render_frame", &RenderFrame, py::arg("mission"), py::arg("step"), py::arg("width") = 1280,
        py::arg("height") = 720, py::arg("density") = true,
        "One frame of `mission` after `step` world steps, as an (height, width, 3) uint8 array.");
}

}  // namespace trackcover::python
