// What one control step of a run was: what the controller believed and what the world was.
#pragma once

#include <Eigen/Core>

#include <array>

#include "rcmsim/control/controller.hpp"
#include "rcmsim/sim/clearance_monitor.hpp"
#include "rcmsim/sim/dynamic_plant.hpp"

namespace rcmsim::run {

/// What the controller saw and did at one step. Its `control` result is the controller's own:
/// the tip and axis from the joints it read, the RCM error to the incision point it targets,
/// its path projection and progress, its phase and its command. Nothing in it is ever replaced
/// by the true state.
struct Belief {
  const control::ControlStepResult* control{nullptr};  ///< the controller's step (never null)
  const control::JointVector* q{nullptr};  ///< rad, the joints as it read them (noise, filter)
  Eigen::Vector3d p_WR{Eigen::Vector3d::Zero()};  ///< m, world: the incision point it targets
};

/// The world's state at the same instant, measured against the true joints and the incision
/// where the patient has it now (docs/outputs.md). Without any disturbance or sensing key the
/// controller's view is the truth, and these are copies of the belief's values.
struct Truth {
  const control::JointVector* q{nullptr};         ///< rad, the true joint positions
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};  ///< m, the tool tip
  Eigen::Vector3d a_W{Eigen::Vector3d::UnitZ()};  ///< 1, the unit tool axis
  Eigen::Vector3d p_WR{Eigen::Vector3d::Zero()};  ///< m, the incision point now
  double rcm_error_m{0.0};        ///< m, the incision point to the tool axis line
  double path_error_m{0.0};       ///< m, tip to the path (rigid with the incision); NaN before
                                  ///< the insertion
  double tip_to_incision_m{0.0};  ///< m
  double rcm_error_trocar_m{0.0};  ///< m, the trocar body's centre to the axis (NaN: kinematic)
  double trocar_force_n{0.0};      ///< N, tool on trocar ring (NaN: kinematic)
  double trocar_displacement_m{0.0};  ///< m, trocar from its anchor (NaN: kinematic)
  double incision_estimate_error_m{0.0};  ///< m, |belief p_WR - true p_WR|
  /// the trocar's joints trocar_x, _y, _z (m) and tilt_x, _y (rad), what a replay poses it by
  /// (NaN: kinematic)
  std::array<double, 5> trocar_q{};
  double perturbation_n{0.0};  ///< N, an outside push's force over the last period (0: none)
  /// the arm's clearance to the patient and table at this step (null: no patient)
  const sim::ClearanceSample* clearance{nullptr};
};

/// One control step k at t_s = k * control.period, after the controller and before the plant
/// moves on: the state every output (CSV row, observer, viewer, Python) reads.
struct StepSample {
  long long k{0};     ///< control step index
  double t_s{0.0};    ///< s, simulated time of the measurement
  bool stopping{false};  ///< a step of the controlled stop after a watchdog abort
  Belief belief;
  Truth truth;
  /// The MuJoCo plant (nullptr in kinematic mode). Its data() brings the poses up to date, which
  /// costs one mj_kinematics: observers call it only when they need poses (e.g. for a frame).
  sim::DynamicPlant* plant{nullptr};
  /// the controller's phase at this step
  control::Phase phase() const { return belief.control->phase; }
};

/// Receives every control step of a run (video recorder, plot collector, ...). Observers must
/// not change the simulation.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Called once per control step.
  virtual void onStep(const StepSample& sample) = 0;
};

}  // namespace rcmsim::run
