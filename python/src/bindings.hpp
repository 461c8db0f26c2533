#pragma once
// The pieces of the _trackcover extension module, one Bind* per file, and the conversions they
// share. C++ work runs with the GIL released; a Python planner takes it back for its calls.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "trackcover/planners/registry.hpp"
#include "trackcover/sim/scenario.hpp"

namespace trackcover::python {

namespace py = pybind11;

void BindErrors(py::module_& m);
void BindScenario(py::module_& m);
void BindSimulation(py::module_& m);
void BindMonteCarlo(py::module_& m);
void BindPythonPlanner(py::module_& m);

// rows[k][i] -> an array of shape (rows, cols, 2).
py::array_t<double> PointTable(const std::vector<std::vector<Eigen::Vector2d>>& rows);
// Each vehicle state's first two components (its position), shape (rows, n, 2).
py::array_t<double> PositionTable(const std::vector<std::vector<Eigen::VectorXd>>& rows);

// The scenario with `planner` (its parameters replaced by `params` when given, or when the name
// differs from the file's) and `seed` when given. Parameter values are written as the
// strings a scenario file would hold, so the registry types and validates them.
sim::Scenario WithPlanner(const sim::Scenario& base, const std::string& planner,
                          const std::optional<std::uint64_t>& seed, const py::dict& params);

// The shipped planners plus the Python planners registered with tc.register_planner: a list of
// (name, class, summary, [(name, type, default, min, max, choices, doc)]) tuples.
planners::PlannerRegistry MakeRegistry(const py::list& python_planners);

// Reads a Python value as the text a scenario file's parameter would hold.
std::string ParamText(const py::handle& value);

}  // namespace trackcover::python
