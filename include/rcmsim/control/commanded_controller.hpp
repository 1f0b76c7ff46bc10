// A command from outside (a Python controller, a viewer's user) scored as the shipped ones are.
#pragma once

#include <Eigen/Geometry>

#include <string>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/controller.hpp"
#include "rcmsim/control/controller_config.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/control/path.hpp"
#include "rcmsim/control/path_follower.hpp"
#include "rcmsim/control/rate_limiter.hpp"

namespace rcmsim::control {

/// A Controller whose joint velocity command is given from outside, one step at a time
/// (setCommand() before each step()). It computes what ControlStack reports of the same joints
/// (the tip, the axis, the RCM error to the incision it targets, the phase, the path's
/// projection and progress) with the same rules: the approach ends when the tip is within
/// config.approach_tolerance of the incision point, the insertion at the path's end. The
/// command itself passes through the same last stage as the shipped methods': with
/// config.limit_mode = Enforce the RateLimiter safety net (out.limited says when it changed the
/// command), with Report nothing. The twist reported is J_E qd_cmd. A non-finite command is
/// passed on as it is, so that the run refuses it (run::Simulation ends the run, naming it).
/// step() allocates nothing.
class CommandedController final : public Controller {
 public:
  /// Validates like ControlStack (std::invalid_argument).
  CommandedController(const ArmModel& arm, const ToolModel& tool, Path path,
                      const Eigen::Vector3d& p_WR, const ControllerConfig& config,
                      std::string name = "external");
  CommandedController(const CommandedController&) = delete;
  CommandedController& operator=(const CommandedController&) = delete;

  /// The next step's command (rad/s, one per joint; std::invalid_argument for another size).
  void setCommand(const JointVector& qd_cmd);
  const char* name() const override { return name_.c_str(); }
  void reset() override;
  void step(const JointVector& q, ControlStepResult& out) override;
  bool brake(ControlStepResult& out) override;
  void setIncisionEstimate(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_WR) override;
  const Eigen::Vector3d& incisionPoint() const override { return state_.p_WR; }
  const Eigen::Vector3d& nominalIncisionPoint() const override { return p_WR_nominal_; }
  double pathDistance(const Eigen::Vector3d& p_W) const override;
  const Path& path() const override { return path_; }
  const ControllerConfig& config() const override { return config_; }
  /// The phase reached.
  Phase phase() const { return state_.phase; }
  /// The kinematics of the last step (flange pose, frames), and its flange Jacobian (6 x dof).
  const KinematicsData& kinematics() const { return kin_; }
  const ArmJacobian& flangeJacobian() const { return J_E_; }

 private:
  struct State {
    Phase phase{Phase::Approach};
    Eigen::Vector3d p_WR{Eigen::Vector3d::Zero()};
    Eigen::Vector3d offset_W{Eigen::Vector3d::Zero()};
    JointVector command;
  };
  ArmModel arm_;
  ToolModel tool_;
  Path path_;
  Eigen::Vector3d p_WR_nominal_;
  ControllerConfig config_;
  std::string name_;
  State initial_{};
  State state_{};
  PathFollower follower_;
  RateLimiter limiter_;
  KinematicsData kin_{};
  ArmJacobian J_E_;
  PathFollowerOutput path_out_{};
};

}  // namespace rcmsim::control
