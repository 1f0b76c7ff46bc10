#include "harnesses.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "rcmsim/description/arm_mjcf.hpp"
#include "rcmsim/description/robot_loader.hpp"
#include "rcmsim/description/urdf_loader.hpp"
#include "rcmsim/scenario/path_csv.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::fuzz {
namespace {

// the contract broken: report and abort, so that libFuzzer keeps the input
[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz contract broken: %s: %s\n", what, detail.c_str());
  std::abort();
}

void oneLine(const char* what, const std::string& message) {
  if (message.empty() || message.find('\n') != std::string::npos) broken(what, "not one line: " + message);
}

}  // namespace

void scenarioText(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const scenario::Scenario s = scenario::loadScenarioFromString(text, "fuzz.yaml", {});
    (void)s;
  } catch (const scenario::ScenarioError& e) {
    oneLine("scenario", e.what());
  } catch (const std::exception& e) {
    broken("scenario: an exception other than ScenarioError", e.what());
  }
}

void pathCsvText(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)scenario::parsePathCsv(text, "fuzz.csv", "fuzz.yaml");
  } catch (const scenario::ScenarioError& e) {
    oneLine("path csv", e.what());
  } catch (const std::exception& e) {
    broken("path csv: an exception other than ScenarioError", e.what());
  }
}

void urdfText(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  description::RobotDescription d;
  try {
    description::RobotSource src;
    src.urdf_path = "fuzz.urdf";
    d = description::loadRobotDescriptionFromString(text, src);
  } catch (const description::UrdfError& e) {
    oneLine("urdf", e.what());
    return;
  } catch (const std::exception& e) {
    broken("urdf: an exception other than UrdfError", e.what());
  }
  // what loads must generate: the MJCF generator takes any description the loader accepts
  try {
    description::ArmMjcfOptions o;
    o.q_servo = control::JointVector::Zero(d.dof());
    const description::ArmMjcf m = description::generateArmMjcf(d, o);
    if (m.dof != d.dof() || m.bodies.empty() || m.actuators.empty()) broken("urdf", "an empty MJCF");
  } catch (const std::exception& e) {
    broken("urdf: the MJCF generator threw on a loaded description", e.what());
  }
}

}  // namespace rcmsim::fuzz
