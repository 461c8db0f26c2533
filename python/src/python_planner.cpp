// Planners written in Python: a tc.Planner subclass registered with tc.register_planner is
// wrapped in a sim::Planner that the C++ world and the Monte-Carlo engine call in the loop, with
// the same typed, validated parameters as the shipped planners.
#include <cmath>
#include <stdexcept>

#include "bindings.hpp"
#include "trackcover/planners/params.hpp"
#include "trackcover/sim/output_folders.hpp"

namespace trackcover::python {
namespace {

// What a Python planner sees at each step (a copy: Python may keep it).
struct PyObservation {
  int step = 0;
  double time = 0.0;
  py::array_t<double> states;     // (n, state dim) when all vehicles share one dim, else positions
  py::array_t<double> positions;  // (n, 2)
  py::list detections;            // tc.Detection so far, in step order
};

py::array_t<double> StateArray(std::span<const Eigen::VectorXd> states) {
  const py::ssize_t n = static_cast<py::ssize_t>(states.size());
  py::ssize_t dim = n > 0 ? states.front().size() : 2;
  for (const Eigen::VectorXd& s : states) {
    if (s.size() != dim) dim = 2;  // mixed dynamics: positions only
  }
  py::array_t<double> out({n, dim});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (py::ssize_t d = 0; d < dim; ++d) o(i, d) = states[i](d);
  }
  return out;
}

class PythonPlanner final : public sim::Planner {
 public:
  PythonPlanner(std::string name, py::object instance)
      : name_(std::move(name)), instance_(std::move(instance)) {}
  ~PythonPlanner() override {
    py::gil_scoped_acquire gil;  // the object is dropped under the GIL, wherever C++ drops us
    instance_ = py::object();
  }
  std::string Name() const override { return name_; }

  void Setup(const sim::Scenario& scenario,
             std::span<const Eigen::VectorXd> initial_states) override {
    py::gil_scoped_acquire gil;
    n_ = scenario.NumSensors();
    instance_.attr("setup")(scenario, StateArray(initial_states));
  }

  void Act(const sim::Observation& observation, std::span<Eigen::Vector2d> controls) override {
    py::gil_scoped_acquire gil;
    PyObservation seen;
    seen.step = observation.step;
    seen.time = observation.time;
    seen.states = StateArray(observation.vehicle_states);
    seen.positions = py::array_t<double>({static_cast<py::ssize_t>(n_), py::ssize_t{2}});
    auto p = seen.positions.mutable_unchecked<2>();
    for (int i = 0; i < n_; ++i) {
      p(i, 0) = observation.vehicle_states[i](0);
      p(i, 1) = observation.vehicle_states[i](1);
    }
    for (const sim::DetectionEvent& d : observation.detections_so_far) seen.detections.append(d);
    const py::object result = instance_.attr("act")(seen);
    const auto u = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
    if (!u || u.ndim() != 2 || u.shape(0) != n_ || u.shape(1) != 2) {
      throw sim::InputError("planner '" + name_ + "': act() must return an array of shape (" +
                            std::to_string(n_) + ", 2), got " +
                            std::string(py::str(py::repr(result))).substr(0, 80));
    }
    auto v = u.unchecked<2>();
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(v(i, 0)) || !std::isfinite(v(i, 1))) {
        throw sim::InputError("planner '" + name_ +
                              "': act() returned a non-finite control for "
                              "vehicle " +
                              std::to_string(i) + " at step " + std::to_string(observation.step));
      }
      controls[i] = Eigen::Vector2d(v(i, 0), v(i, 1));
    }
  }

  std::vector<Eigen::Vector2d> PlannedPath(int vehicle) const override {
    py::gil_scoped_acquire gil;
    if (!py::hasattr(instance_, "planned_path")) return {};
    const auto path = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
        instance_.attr("planned_path")(vehicle));
    std::vector<Eigen::Vector2d> out;
    if (!path || path.ndim() != 2 || path.shape(1) != 2) return out;
    for (py::ssize_t j = 0; j < path.shape(0); ++j) out.emplace_back(path.at(j, 0), path.at(j, 1));
    return out;
  }

 private:
  std::string name_;
  py::object instance_;
  int n_ = 0;
};

planners::ParamType ParseType(const std::string& type) {
  if (type == "float") return planners::ParamType::kDouble;
  if (type == "int") return planners::ParamType::kInt;
  if (type == "bool") return planners::ParamType::kBool;
  if (type == "choice") return planners::ParamType::kChoice;
  throw sim::InputError("parameter type '" + type + "': expected float, int, bool or choice");
}

py::object TypedValue(const planners::ParamDecl& decl, const planners::ParamValues& values) {
  switch (decl.type) {
    case planners::ParamType::kDouble:
      return py::float_(values.Double(decl.name));
    case planners::ParamType::kInt:
      return py::int_(values.Int(decl.name));
    case planners::ParamType::kBool:
      return py::bool_(values.Bool(decl.name));
    case planners::ParamType::kChoice:
      return py::str(values.Choice(decl.name));
  }
  throw std::logic_error("unknown parameter type");
}

}  // namespace

planners::PlannerRegistry MakeRegistry(const py::list& python_planners) {
  planners::PlannerRegistry registry = planners::BuiltinPlanners();
  for (const py::handle& item : python_planners) {
    const py::tuple entry_spec = item.cast<py::tuple>();
    planners::PlannerEntry entry;
    entry.name = entry_spec[0].cast<std::string>();
    const py::object cls = py::reinterpret_borrow<py::object>(entry_spec[1]);
    entry.summary = entry_spec[2].cast<std::string>();
    for (const py::handle& p : entry_spec[3].cast<py::list>()) {
      const py::tuple d = p.cast<py::tuple>();
      planners::ParamDecl decl;
      decl.name = d[0].cast<std::string>();
      decl.type = ParseType(d[1].cast<std::string>());
      decl.default_value = ParamText(d[2]);
      if (!d[3].is_none()) decl.min = d[3].cast<double>();
      if (!d[4].is_none()) decl.max = d[4].cast<double>();
      decl.choices = d[5].cast<std::vector<std::string>>();
      decl.doc = d[6].cast<std::string>();
      entry.params.push_back(std::move(decl));
    }
    const std::vector<planners::ParamDecl> decls = entry.params;
    const std::string name = entry.name;
    // Holds the class under the GIL-free C++ side: copied only while the GIL is held.
    const auto shared_cls = std::shared_ptr<py::object>(new py::object(cls), [](py::object* o) {
      py::gil_scoped_acquire gil;
      delete o;
    });
    entry.make = [shared_cls, decls, name](const planners::PlanningContext&,
                                           const planners::ParamValues& values) {
      py::gil_scoped_acquire gil;
      py::dict kwargs;
      for (const planners::ParamDecl& decl : decls)
        kwargs[py::str(decl.name)] = TypedValue(decl, values);
      return std::unique_ptr<sim::Planner>(
          std::make_unique<PythonPlanner>(name, (*shared_cls)(**kwargs)));
    };
    registry.Add(std::move(entry));
  }
  return registry;
}

void BindPythonPlanner(py::module_& m) {
  py::class_<sim::DetectionEvent>(m, "Detection", "Sensor `sensor` saw target `target` at `step`.")
      .def_readonly("step", &sim::DetectionEvent::step)
      .def_readonly("time", &sim::DetectionEvent::time)
      .def_readonly("sensor", &sim::DetectionEvent::sensor)
      .def_readonly("target", &sim::DetectionEvent::target)
      .def("__repr__", [](const sim::DetectionEvent& d) {
        return "<Detection step " + std::to_string(d.step) + " sensor " + std::to_string(d.sensor) +
               " target " + std::to_string(d.target) + ">";
      });
  py::class_<PyObservation>(m, "Observation",
                            "What a planner sees at the start of a step: never the true track.")
      .def_readonly("step", &PyObservation::step)
      .def_readonly("time", &PyObservation::time)
      .def_readonly("states", &PyObservation::states)
      .def_readonly("positions", &PyObservation::positions)
      .def_readonly("detections", &PyObservation::detections);
  m.def(
      "_builtin_planners",
      [] {
        py::list out;
        const planners::PlannerRegistry registry = planners::BuiltinPlanners();
        for (const planners::PlannerEntry& e : registry.Entries()) {
          py::list params;
          for (const planners::ParamDecl& d : e.params) {
            py::dict p;
            p["name"] = d.name;
            p["type"] = planners::ToString(d.type);
            p["default"] = d.default_value;
            p["min"] = d.min ? py::object(py::float_(d.min->value)) : py::none();
            p["max"] = d.max ? py::object(py::float_(d.max->value)) : py::none();
            p["min_exclusive"] = d.min && d.min->exclusive;
            p["max_exclusive"] = d.max && d.max->exclusive;
            p["choices"] = d.choices;
            p["doc"] = d.doc;
            params.append(p);
          }
          out.append(py::make_tuple(e.name, e.summary, params));
        }
        return out;
      },
      "(name, summary, parameters) of every shipped planner.");
}

}  // namespace trackcover::python
