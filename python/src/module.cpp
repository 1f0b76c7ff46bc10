// The compiled part of the `rcmsim` Python package (rcmsim._rcmsim): bindings over the C++
// library, and nothing of its logic (docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.hpp"

#include "rcmsim/description/robot_loader.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::python {

void registerErrors(py::module_& m) {
  (void)m;
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](const std::string& message, const std::string& file,
                          const std::string& key, int line) {
      const py::object cls = py::module_::import("rcmsim.errors").attr("ScenarioError");
      const py::object exc = cls(message, file, key.empty() ? py::object(py::none()) : py::str(key),
                                 line > 0 ? py::object(py::int_(line)) : py::object(py::none()));
      PyErr_SetObject(cls.ptr(), exc.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      raise(e.what(), e.file(), e.key(), e.line());
    } catch (const description::UrdfError& e) {
      raise(e.what(), "", "", 0);
    } catch (const sim::WorldError& e) {
      raise(e.what(), "", "", 0);
    }
  });
}

}  // namespace rcmsim::python

PYBIND11_MODULE(_rcmsim, m) {
  namespace rp = rcmsim::python;
  m.doc() = "rcmsim's C++ library: scenarios, simulations and runs (import rcmsim, not this)";
  m.attr("__version__") = RCMSIM_VERSION;
  m.attr("_source_model_dir") = RCMSIM_SOURCE_MODEL_DIR;
  rp::registerErrors(m);
  rp::bindScenario(m);
  rp::bindSimulation(m);
  rp::bindRuns(m);
}
