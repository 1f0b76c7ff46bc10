// Builds the control core's ArmModel from a URDF file (urdfdom).
#pragma once

#include <stdexcept>
#include <string>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::description {

/// Thrown for a missing, unreadable or malformed URDF, or one that does not describe a serial
/// 7-revolute-joint chain to the tip link. what() is one line that names the file and the problem.
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the chain from the URDF's root link to `tip_link` (default "flange"). The chain must
/// hold exactly 7 revolute joints (fixed joints are folded into the neighbouring transforms).
/// Joint limits and velocity limits come from each joint's <limit>. The base pose is identity.
control::ArmModel loadArmModelFromUrdf(const std::string& path,
                                       const std::string& tip_link = "flange");

/// Same as loadArmModelFromUrdf() but from URDF text; `source_name` is used in error messages.
control::ArmModel loadArmModelFromUrdfString(const std::string& xml, const std::string& source_name,
                                             const std::string& tip_link = "flange");

}  // namespace rcmsim::description
