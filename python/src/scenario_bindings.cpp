// Scenarios (strict loading, with file, line and key on every refusal), errors, and the coverage
// model's P_d with its gradient at many points.
#include <cmath>
#include <memory>

#include "bindings.hpp"
#include "trackcover/sim/coverage.hpp"
#include "trackcover/sim/output_files.hpp"
#include "trackcover/sim/output_folders.hpp"
#include "trackcover/sim/resources.hpp"
#include "trackcover/sim/scenario_loader.hpp"

namespace trackcover::python {
namespace {

// ScenarioError -> tc.ScenarioError (a ValueError) carrying file, line, column and key.
void RaiseScenarioError(const py::object& type, const sim::ScenarioError& e) {
  py::object error = type(e.what());
  error.attr("file") = e.where().file;
  error.attr("line") = e.where().line;
  error.attr("column") = e.where().column;
  error.attr("key") = e.key_path();
  error.attr("reason") = e.message();
  PyErr_SetObject(type.ptr(), error.ptr());
}

sim::Scenario Load(const std::string& path) {
  sim::Scenario scenario = sim::LoadScenarioFile(path);
  return scenario;
}

// The coverage model of a scenario, built once (its belief precomputation), queried many times.
class CoverageQuery {
 public:
  explicit CoverageQuery(const sim::Scenario& scenario) : scenario_(scenario) {
    for (int g = 0; g < static_cast<int>(scenario_.targets.size()); ++g) {
      models_.push_back(sim::CoverageModel::Build(scenario_, g));
    }
  }

  py::tuple Pd(double t, const py::array_t<double, py::array::c_style | py::array::forcecast>& at,
               double radius, bool exact) const {
    const double t0 = scenario_.t0;
    const double tf = scenario_.tf;
    if (!(t >= t0 && t <= tf)) {
      throw sim::InputError("t = " + sim::FormatNumber(t) + " is outside the target model's [" +
                            sim::FormatNumber(t0) + ", " + sim::FormatNumber(tf) + "] s");
    }
    if (!(radius > 0.0) || !std::isfinite(radius)) {
      throw sim::InputError("radius must be a positive finite number");
    }
    if (at.ndim() != 2 || at.shape(1) != 2) {
      throw sim::InputError("points must be an array of shape (N, 2)");
    }
    const py::ssize_t n = at.shape(0);
    auto points = at.unchecked<2>();
    for (py::ssize_t j = 0; j < n; ++j) {
      if (!std::isfinite(points(j, 0)) || !std::isfinite(points(j, 1))) {
        throw sim::InputError("points[" + std::to_string(j) + "] is not finite");
      }
    }
    py::array_t<double> p(n);
    py::array_t<double> grad({n, static_cast<py::ssize_t>(2)});
    auto p_out = p.mutable_unchecked<1>();
    auto g_out = grad.mutable_unchecked<2>();
    {
      py::gil_scoped_release release;
      // Several targets: the expected number in the disk, sum of count x P_d over the groups.
      std::vector<sim::FastCoverage> fast;
      if (!exact) {
        for (const sim::CoverageModel& model : models_)
          fast.emplace_back(model, std::vector<double>{t});
      }
      for (py::ssize_t j = 0; j < n; ++j) {
        const Eigen::Vector2d s(points(j, 0), points(j, 1));
        double p_sum = 0.0;
        Eigen::Vector2d g_sum = Eigen::Vector2d::Zero();
        for (std::size_t m = 0; m < models_.size(); ++m) {
          Eigen::Vector2d g = Eigen::Vector2d::Zero();
          const double pm =
              exact ? models_[m].ExactPd(t, s, radius, &g) : fast[m].Pd(0, s, radius, &g);
          const double count = scenario_.targets[m].count;
          p_sum += count * pm;
          g_sum += count * g;
        }
        p_out(j) = p_sum;
        g_out(j, 0) = g_sum.x();
        g_out(j, 1) = g_sum.y();
      }
    }
    return py::make_tuple(p, grad);
  }

 private:
  sim::Scenario scenario_;
  std::vector<sim::CoverageModel> models_;  // one per target group
};

}  // namespace

namespace {

// rows[a][i] -> out(a, i, :) = the first two components of each entry.
template <typename Row>
py::array_t<double> Table(const std::vector<Row>& rows) {
  const py::ssize_t k = static_cast<py::ssize_t>(rows.size());
  const py::ssize_t n = k > 0 ? static_cast<py::ssize_t>(rows.front().size()) : 0;
  py::array_t<double> out({k, n, static_cast<py::ssize_t>(2)});
  auto o = out.mutable_unchecked<3>();
  for (py::ssize_t a = 0; a < k; ++a) {
    for (py::ssize_t i = 0; i < n; ++i) {
      o(a, i, 0) = rows[a][i](0);
      o(a, i, 1) = rows[a][i](1);
    }
  }
  return out;
}

}  // namespace

py::array_t<double> PointTable(const std::vector<std::vector<Eigen::Vector2d>>& rows) {
  return Table(rows);
}

py::array_t<double> PositionTable(const std::vector<std::vector<Eigen::VectorXd>>& rows) {
  return Table(rows);
}

std::string ParamText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value)) return py::str(value);
  if (py::isinstance<py::float_>(value)) {
    return sim::FormatNumber(value.cast<double>(), "planner parameter");
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw sim::InputError("a planner parameter must be a bool, int, float or str, got " +
                        std::string(py::str(value.get_type())));
}

sim::Scenario WithPlanner(const sim::Scenario& base, const std::string& planner,
                          const std::optional<std::uint64_t>& seed, const py::dict& params) {
  sim::Scenario scenario = base;
  if (seed) scenario.seed = *seed;
  if (planner != scenario.planner.name || !params.empty()) {
    if (planner != scenario.planner.name) scenario.planner.params.clear();
    scenario.planner.name = planner;
    scenario.planner.where = sim::SourceLocation{"python (planner=)", 0, 0};
  }
  for (const auto& [key, value] : params) {
    sim::PlannerParam param{key.cast<std::string>(), ParamText(value),
                            sim::SourceLocation{"python (params=)", 0, 0}};
    std::erase_if(scenario.planner.params,
                  [&](const sim::PlannerParam& p) { return p.key == param.key; });
    scenario.planner.params.push_back(std::move(param));
  }
  return scenario;
}

void BindErrors(py::module_& m) {
  static py::exception<sim::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  static py::exception<sim::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<sim::OutputError> output_error(m, "OutputError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sim::ScenarioError& e) {
      RaiseScenarioError(scenario_error, e);
    } catch (const sim::InputError& e) {
      input_error(e.what());
    } catch (const sim::OutputError& e) {
      output_error(e.what());
    }
  });
}

void BindScenario(py::module_& m) {
  py::class_<sim::Scenario>(m, "Scenario", "A loaded, checked scenario (immutable from Python).")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("description", &sim::Scenario::description)
      .def_readonly("source_file", &sim::Scenario::source_file)
      .def_readonly("seed", &sim::Scenario::seed)
      .def_readonly("t0", &sim::Scenario::t0)
      .def_readonly("tf", &sim::Scenario::tf)
      .def_readonly("time_step", &sim::Scenario::time_step)
      .def_property_readonly("num_sensors", &sim::Scenario::NumSensors)
      .def_property_readonly("num_steps", &sim::Scenario::NumSteps)
      .def_property_readonly("planner", [](const sim::Scenario& s) { return s.planner.name; })
      .def_property_readonly("planner_params",
                             [](const sim::Scenario& s) {
                               py::dict params;
                               for (const sim::PlannerParam& p : s.planner.params) {
                                 params[py::str(p.key)] = p.value;
                               }
                               return params;
                             })
      .def_property_readonly("region",
                             [](const sim::Scenario& s) {
                               py::dict r;
                               r["x_min"] = s.region.x_min;
                               r["x_max"] = s.region.x_max;
                               r["y_min"] = s.region.y_min;
                               r["y_max"] = s.region.y_max;
                               return r;
                             })
      .def_property_readonly("fov_radii",
                             [](const sim::Scenario& s) {
                               py::array_t<double> r(s.NumSensors());
                               for (int i = 0; i < s.NumSensors(); ++i) {
                                 r.mutable_at(i) = s.sensors[i].fov_radius;
                               }
                               return r;
                             })
      .def_property_readonly("times",
                             [](const sim::Scenario& s) {
                               py::array_t<double> t(s.NumSteps() + 1);
                               for (int k = 0; k <= s.NumSteps(); ++k)
                                 t.mutable_at(k) = s.TimeAt(k);
                               return t;
                             })
      .def(
          "initial_positions",
          [](const sim::Scenario& s, std::optional<std::uint64_t> seed) {
            const std::vector<Eigen::Vector2d> starts =
                sim::InitialPositions(s, seed.value_or(s.seed));
            return PointTable({starts});
          },
          py::arg("seed") = py::none(),
          "The sensors' start positions for `seed` (default: the scenario's), shape (1, n, 2).")
      .def("__repr__", [](const sim::Scenario& s) {
        return "<trackcover.Scenario '" + s.name + "': " + std::to_string(s.NumSensors()) +
               " sensors, " + std::to_string(s.NumSteps()) + " steps, planner " + s.planner.name +
               ">";
      });

  m.def("load_scenario", &Load, py::arg("path"),
        "Loads a scenario file strictly; refusals raise ScenarioError with file, line, key.");
  m.def("_scenario_from_text", &sim::LoadScenarioText, py::arg("text"), py::arg("name"));

  py::class_<CoverageQuery>(m, "CoverageModel",
                            "The analytic P_d (eq. 13-15) of a scenario's target model, built "
                            "once and queried at many points.")
      .def(py::init<const sim::Scenario&>(), py::arg("scenario"),
           py::call_guard<py::gil_scoped_release>())
      .def("pd", &CoverageQuery::Pd, py::arg("t"), py::arg("points"), py::arg("radius"),
           py::arg("exact") = false,
           "(p, grad): P_d of a disk of `radius` centred at each of the (N, 2) points at time t, "
           "shapes (N,) and (N, 2); exact=True integrates eq. 13-14 directly, else the fast "
           "grid path.");
}

}  // namespace trackcover::python
