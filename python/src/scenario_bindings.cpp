// rcmsim.Scenario: loading with the command line's validation and overrides, as YAML and dict.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdlib>

#include "bindings.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"

namespace rcmsim::python {
namespace {

using Params = std::vector<std::pair<std::string, std::string>>;

std::vector<scenario::ParamOverride> overridesOf(const Params& params) {
  std::vector<scenario::ParamOverride> o;
  for (const auto& [key, value] : params) o.push_back({key, value});
  return o;
}

// a YAML scalar as Python: null, bool, int, float, else str (quoted scalars stay str)
py::object scalar(const YAML::Node& n) {
  const std::string& t = n.Scalar();
  if (n.Tag() == "!") return py::str(t);
  if (t == "null" || t == "~") return py::none();
  if (t == "true") return py::bool_(true);
  if (t == "false") return py::bool_(false);
  long long i = 0;
  const auto ri = std::from_chars(t.data(), t.data() + t.size(), i);
  if (ri.ec == std::errc() && ri.ptr == t.data() + t.size()) return py::int_(i);
  char* end = nullptr;
  const double d = std::strtod(t.c_str(), &end);
  if (!t.empty() && end == t.c_str() + t.size()) return py::float_(d);
  return py::str(t);
}

py::object toPython(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = toPython(kv.second);
    return std::move(d);
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& v : n) l.append(toPython(v));
    return std::move(l);
  }
  if (n.IsScalar()) return scalar(n);
  return py::none();
}

}  // namespace

void bindScenario(py::module_& m) {
  py::class_<scenario::Scenario>(m, "Scenario", "A loaded, validated scenario (immutable)")
      .def_property_readonly("name", [](const scenario::Scenario& s) { return s.name; })
      .def_property_readonly("source", [](const scenario::Scenario& s) { return s.source; })
      .def_property_readonly("params",
                             [](const scenario::Scenario& s) {
                               Params p;
                               for (const auto& o : s.overrides) p.emplace_back(o.key, o.value);
                               return p;
                             })
      .def_property_readonly("dof_hint", [](const scenario::Scenario& s) {
        return static_cast<int>(s.robot.initial_q.size());
      })
      .def("validate", &scenario::Scenario::validate,
           "Checks every range and cross-key rule again (ScenarioError when one fails)")
      .def("to_yaml", [](const scenario::Scenario& s) { return scenario::toYaml(s); },
           "Every key as the run folder's scenario.yaml writes it")
      .def("to_dict",
           [](const scenario::Scenario& s) { return toPython(YAML::Load(scenario::toYaml(s))); },
           "Every key, defaults included, as nested dicts (SI units)")
      .def("__repr__", [](const scenario::Scenario& s) {
        return "<rcmsim.Scenario '" + s.name + "' from " + s.source + ">";
      });

  m.def(
      "_load_scenario",
      [](const std::string& path, const Params& params) {
        return scenario::loadScenario(path, overridesOf(params));
      },
      py::arg("path"), py::arg("params"));
  // the scenario as it is, with more overrides on top: read from its own YAML (every key, the
  // paths absolute), so that a file changed on disk since does not change it
  m.def(
      "_with_params",
      [](const scenario::Scenario& s, const Params& params) {
        scenario::Scenario out =
            scenario::loadScenarioFromString(scenario::toYaml(s), s.source, overridesOf(params));
        std::vector<scenario::ParamOverride> all = s.overrides;
        for (const auto& o : overridesOf(params)) all.push_back(o);
        out.overrides = all;
        return out;
      },
      py::arg("scenario"), py::arg("params"));
}

}  // namespace rcmsim::python
