// The `trackcover._trackcover` extension module; the package's __init__.py wraps it.
#include "bindings.hpp"

PYBIND11_MODULE(_trackcover, m) {
  m.doc() = "trackcover's C++ core: scenarios, coverage, planning, missions, Monte-Carlo, frames";
  trackcover::python::BindErrors(m);
  trackcover::python::BindScenario(m);
  trackcover::python::BindPythonPlanner(m);
  trackcover::python::BindSimulation(m);
  trackcover::python::BindMonteCarlo(m);
}
