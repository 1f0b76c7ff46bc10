// Private to the Python module: the parts of the bindings that its files share.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "rcmsim/run/simulation.hpp"

namespace rcmsim::python {

namespace py = pybind11;

/// Raises rcmsim.ScenarioError (exit-code category 2) for every bad-input exception of the
/// library, and keeps the library's one-line message.
void registerErrors(py::module_& m);
void bindScenario(py::module_& m);
void bindSimulation(py::module_& m);
void bindRuns(py::module_& m);

/// The observation a Python controller gets at step k (see docs/python.md): what a real robot
/// may measure, computed from the joints as read, and the truth kept apart.
py::object makeObservation(run::Simulation& sim, const run::Observation& o);
/// The arm, path and tool a controller's reset(info) gets.
py::dict controllerInfo(run::Simulation& sim);
/// A joint command from Python: a 1-D float array of `dof` finite values; ValueError naming
/// both sizes, the dtype or the bad joint otherwise.
control::JointVector commandFromPython(const py::handle& value, int dof);

}  // namespace rcmsim::python
