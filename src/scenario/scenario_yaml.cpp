#include "rcmsim/scenario/scenario_yaml.hpp"

#include <sstream>

#include "settings.hpp"

namespace rcmsim::scenario {

std::string toYaml(const Scenario& s) {
  std::ostringstream y;
  y << "# the scenario as rcmsim ran it: every key, defaults included (SI units; docs/scenario-format.md)\n"
    << "# from: " << s.source << "\n";
  for (const auto& o : s.overrides) y << "# --param " << o.key << "=" << o.value << "\n";
  // every section from the settings table; paths are absolute, so that the file runs from the
  // run folder
  detail::writeSettings(y, "", detail::topLevelSettings(), s);
  detail::writeSettings(y, "kinematic", detail::kinematicSettings(), s.kinematic);
  detail::writeSettings(y, "control", detail::controlSettings(), s.control);
  detail::writeSettings(y, "physics", detail::physicsSettings(), s.physics);
  detail::writeSettings(y, "robot", detail::robotSettings(), s.robot);
  detail::writeSettings(y, "tool", detail::toolSettings(), s.tool);
  detail::writeSettings(y, "trocar", detail::trocarSettings(), s.trocar);
  detail::writeSettings(y, "watchdog", detail::watchdogSettings(), s.watchdog);
  detail::writeSettings(y, "output", detail::outputSettings(), s.output);
  detail::writeSettings(y, "sensing", detail::sensingSettings(), s.sensing);
  detail::writeSettings(y, "disturbance", detail::disturbanceSettings(), s.disturbance);
  detail::writeSettings(y, "patient", detail::patientSettings(), s.patient);
  detail::writeSettings(y, "path", detail::pathSettings(), s.path);
  detail::writeSettings(y, "expect", detail::expectSettings(), s.expect);
  return y.str();
}

}  // namespace rcmsim::scenario
