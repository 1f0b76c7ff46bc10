// How a scenario becomes the parts of a simulation: the controller's configuration, the world's,
// the compiled MuJoCo world, the controller, and the step budget.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "rcmsim/control/controller.hpp"
#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/scenario/scenario.hpp"
#include "rcmsim/sim/mujoco_ptr.hpp"
#include "rcmsim/sim/world_config.hpp"

namespace rcmsim::run {

/// The most control steps a run takes unless told otherwise (`rcmsim run --max-steps N`): 10^8,
/// 28 h of a 1 kHz loop, about 12 min of wall time on the dynamic plant.
constexpr long long kDefaultMaxControlSteps = 100000000;

/// Throws scenario::ScenarioError naming `duration` when min(duration, max_sim_time) /
/// control.period is more than max_steps control steps (the message gives both and names
/// --max-steps), so that a run that would not end in a reasonable time is refused up front.
void checkStepBudget(const scenario::Scenario& s, std::optional<double> max_sim_time,
                     long long max_steps);

/// What a controller is built from: the scenario's arm, tool, reference path (m, world), nominal
/// incision point (m, world) and controller configuration (gains, limits, period).
struct ControllerContext {
  const control::ArmModel& arm;
  const control::ToolModel& tool;
  const control::Path& path;
  const Eigen::Vector3d& p_WR;
  const control::ControllerConfig& config;
};

/// Builds the controller a Simulation drives. An empty factory builds control::ControlStack
/// with the scenario's control.method (makeController()).
using ControllerFactory =
    std::function<std::unique_ptr<control::Controller>(const ControllerContext& context)>;

/// The shipped controller for a context: control::ControlStack with context.config.method.
std::unique_ptr<control::Controller> makeController(const ControllerContext& context);

/// The controller configuration a scenario asks for, with the command limits of its arm (the
/// URDF's velocity limits, the acceleration and jerk limits given or derived).
control::ControllerConfig controllerConfigFor(const scenario::Scenario& s, const RobotSetup& robot);
/// The world configuration a scenario asks for, with the arm's generated MJCF.
sim::WorldConfig worldConfigFor(const scenario::Scenario& s, const RobotSetup& robot);
/// Compiles the scenario's world from `template_path` (<model dir>/world.xml.in). When MuJoCo
/// rejects a mesh of the arm, it warns (stderr, one line) and compiles again with stand-ins.
sim::MjModelPtr loadScenarioWorld(const std::string& template_path, const scenario::Scenario& s,
                                  const RobotSetup& robot);

}  // namespace rcmsim::run
