// The world a Simulation steps: the kinematic plant or the MuJoCo one behind one interface.
#pragma once

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/kinematic_plant.hpp"
#include "rcmsim/sim/dynamic_plant.hpp"

namespace rcmsim::run {

/// What run::Simulation needs of the world it drives, so that its loop has no mode branches.
/// Positions are in the world frame (m); every query is cheap and allocates nothing, except
/// failure(), which is called once, when a step failed.
class Plant {
 public:
  virtual ~Plant() = default;
  /// Puts the arm at rest at q0 (rad), time 0, and everything else at its start.
  virtual void reset(const control::JointVector& q0) = 0;
  /// The true joint positions (rad).
  virtual control::JointVector q() const = 0;
  /// The joint velocities (rad/s): the simulated ones (MuJoCo), or the last command the
  /// kinematic plant followed (zero at rest).
  virtual control::JointVector qd() const = 0;
  /// Advances one control period under the joint velocity command qd_cmd (rad/s) and the flange
  /// twist twist_E it realises (the kinematic pose plant integrates the twist).
  virtual sim::StepStatus step(const control::JointVector& qd_cmd, const control::Twist& twist_E) = 0;
  /// The abort reason for a failed step from time t_s (s), one line.
  virtual std::string failure(sim::StepStatus status, double t_s) const = 0;
  /// True for a world with a trocar body (the MuJoCo plant): force and displacement are real.
  virtual bool hasTrocar() const = 0;
  /// The trocar's centre now; the nominal incision point without a trocar body.
  virtual Eigen::Vector3d trocarCentreWorld() const = 0;
  /// Where the incision is now (it moves with a breathing mount); the nominal point otherwise.
  virtual Eigen::Vector3d incisionNow() const = 0;
  /// N, the tool's contact force on the trocar ring (NaN without a trocar body).
  virtual double trocarForce() const = 0;
  /// N, world: the tool's contact force on the trocar ring, as a vector (zero without a trocar
  /// body). A payload-compensated wrist force/torque sensor reads its reverse.
  virtual Eigen::Vector3d trocarForceWorld() const = 0;
  /// m, the trocar's displacement from its (moving) anchor (NaN without a trocar body).
  virtual double trocarDisplacement() const = 0;
  /// Pushes body `body` with the wrench f_W (N, N m, world, at its centre of mass) from the
  /// next step on (zero: released); false, and nothing done, for a world without bodies to push
  /// (the kinematic plant). Throws as sim::DynamicPlant::setBodyWrench.
  virtual bool setBodyWrench(int body, const Eigen::Matrix<double, 6, 1>& f_W) = 0;
  /// The trocar's joints (m, m, m, rad, rad: sim::DynamicPlant::trocarJoints); NaN without a
  /// trocar body.
  virtual std::array<double, 5> trocarJoints() const = 0;
  /// The MuJoCo plant, for observers that render it; nullptr for the kinematic plant.
  virtual sim::DynamicPlant* dynamic() { return nullptr; }
};

/// The kinematic plant of `arm` in `mode`, stepped with `period` (s); `p_WR` is the nominal
/// incision point it reports as the trocar's and the incision's position.
std::unique_ptr<Plant> makeKinematicPlant(const control::ArmModel& arm, control::PlantMode mode,
                                          double period, const Eigen::Vector3d& p_WR);
/// The MuJoCo plant on `model`, stepped every `period` (s) with `integrator`, its trocar mount
/// moving by `motion`, each physics step at the ring split into `contact_substeps`.
std::unique_ptr<Plant> makeDynamicPlant(sim::MjModelShared model, double period,
                                        sim::Integrator integrator, const sim::TrocarMotion& motion,
                                        int contact_substeps);

}  // namespace rcmsim::run
