// A scenario: everything one simulation run needs, as plain data mirroring the YAML sections.
// The YAML format, every key, unit, default and range is documented in docs/scenario-format.md.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/patient_geometry.hpp"
#include "rcmsim/control/command_limits.hpp"
#include "rcmsim/control/controller_config.hpp"
#include "rcmsim/scenario/param_override.hpp"

namespace rcmsim::scenario {

/// `mode`: which plant the controller drives.
enum class Mode { kKinematic, kDynamic };
/// `kinematic.integration`: what the kinematic plant integrates (kinematic mode only).
enum class KinematicIntegration { kPose, kJoint };
/// `control.nullspace`: how the alignment task's null-space projector is built (the control
/// library's own enum: no second copy to map).
using NullspaceMethod = control::NullSpaceMethod;
/// `control.limits`: whether the command limits are enforced or only measured.
using LimitsMode = control::LimitMode;
/// `physics.integrator`: how the dynamic plant advances (docs/world-model.md).
enum class PhysicsIntegrator { kImplicitFast, kImplicit };
/// `path.frame`: the frame the path points are given in.
enum class PathFrame { kTrocar, kWorld };
/// `path.type`: how the reference polyline is given or generated.
enum class PathType { kPolyline, kHelix, kCircle, kCsv };
/// `control.incision_estimate`: where the controller takes the incision point from.
/// kNominal: trocar.position, fixed; kMeasured: where the patient holds the incision, from the
/// tracked trocar and the wrist force it takes (the wall's compliance); kTracker: the tracked
/// trocar's centre alone, where the tool may have pushed it (the earlier estimate).
enum class IncisionEstimate { kNominal, kMeasured, kTracker };
/// True for an estimate read from the trocar each step (measured, tracker).
inline bool tracksIncision(IncisionEstimate e) { return e != IncisionEstimate::kNominal; }
/// `control.method`: the insertion law (docs/controllers.md).
using ControlMethodKind = control::ControlMethod;
/// `output.camera`: the video camera.
enum class CameraView { kOverview, kIncision, kFree };

/// `kinematic:` section (ignored in dynamic mode).
struct KinematicConfig {
  KinematicIntegration integration{KinematicIntegration::kPose};  // pose: flange pose from twist
};

/// `control:` section. It is the controller's own configuration (control::ControllerConfig:
/// each key of the section sets one of its members, `limits` sets limit_mode), with a scenario's
/// defaults, plus what only a scenario decides. The arm's command limits (`limits`) are filled
/// in when the arm is read (run::controllerConfigFor).
struct ControlConfig : control::ControllerConfig {
  /// The scenario's defaults where they are not the library's (the library's are the paper's
  /// experiment, 0.1 s and unlimited): a 1 kHz loop whose every command respects the arm's
  /// limits.
  ControlConfig() {
    period = 0.001;                          // s (> 0, <= 1)
    limit_mode = control::LimitMode::Enforce;  // docs/command-limits.md
  }
  // nominal: trocar.position (+ registration error), fixed; measured: the trocar's position and
  // the wrist force read each step, the incision where the wall's springs hold it; tracker: the
  // trocar's position alone (dynamic mode; see sensing), docs/disturbances.md
  IncisionEstimate incision_estimate{IncisionEstimate::kNominal};
  // control.augmented.k_task and k_rcm (augmented_jacobian only); unset: -beta and lambda, equal
  // bandwidth. augmented.damping and the weighted gains are the base's members.
  std::optional<double> augmented_k_task;  // 1/s, tip return-to-path gain (> 0, k*period <= 2)
  std::optional<double> augmented_k_rcm;   // 1/s, RCM point gain (> 0, k*period <= 2)
  /// k_task and k_rcm as used: the set values, else -beta and lambda.
  double augmentedKTask() const { return augmented_k_task.value_or(-beta); }
  double augmentedKRcm() const { return augmented_k_rcm.value_or(lambda); }
  /// The controller's configuration for an arm with these command limits: this one, with
  /// k_task and k_rcm resolved.
  control::ControllerConfig controllerConfig(const control::CommandLimits& arm_limits) const {
    control::ControllerConfig c = *this;
    c.limits = arm_limits;
    c.augmented.k_task = augmentedKTask();
    c.augmented.k_rcm = augmentedKRcm();
    return c;
  }
};
/// `sensing:` section: what the controller reads, and how late (docs/disturbances.md).
struct SensingConfig {
  double trocar_delay{0.0};             // s, age of the trocar reading (measured estimate; a
                                        // whole number of control periods, <= 1)
  double trocar_noise_std{0.0};         // m, white noise per axis on the trocar reading (<= 0.01)
  double trocar_filter{0.025};          // s, time constant of the estimate's tracking filter
                                        // ((0, 1], >= 2 control periods)
  double joint_noise_std{0.0};          // rad, white noise on each measured joint (<= 0.1)
  // Hz, complementary filter of the joint readings (0: off; <= 0.5 / control.period); unset:
  // chosen from the noise, kAutoJointFilterCutoff with joint noise, off without
  std::optional<double> joint_filter_cutoff;
  // s, time constant of the tracker whose velocity is fed forward (>= 4 control periods, <= 1);
  // unset: trocar_filter without reading noise, twice it with trocar or wrist noise
  std::optional<double> trocar_feedforward_filter;
  int command_delay{0};                 // control periods before a command takes effect (0..1000)
  double wrist_force_noise_std{0.0};    // N, white noise per axis on the wrist force reading
                                        // (`measured` only; <= 1)
  double wrist_force_filter{0.05};      // s, time constant of the wrist force's low-pass
                                        // (`measured` only; [0, 1])
  double wall_stiffness_scale{1.0};     // 1, the wall stiffness the estimate assumes over the
                                        // mount's true one (`measured` only; [0.1, 10])
  // Hz, the breathing rate the estimate's breath model assumes (a ventilated patient: read from
  // the ventilator; 0: no breath model); unset: disturbance.trocar_motion.frequency
  std::optional<double> ventilator_rate;
  double breathing_filter{0.7};         // s, time constant of the estimate with the breath model
                                        // (`measured` with noisy readings; >= 4 periods, <= 5)
  static constexpr double kAutoJointFilterCutoff = 5.0;  // Hz, with joint noise
  /// Hz: joint_filter_cutoff, or its default for the noise (0 without joint noise).
  double jointFilterCutoff() const {
    return joint_filter_cutoff.value_or(joint_noise_std > 0.0 ? kAutoJointFilterCutoff : 0.0);
  }
  /// True when a reading the incision estimate takes is noisy (trocar or wrist).
  bool incisionReadingNoisy() const { return trocar_noise_std > 0.0 || wrist_force_noise_std > 0.0; }
  /// A copy with trocar_feedforward_filter unset (its default).
  SensingConfig withoutFeedforwardFilter() const {
    SensingConfig c = *this;
    c.trocar_feedforward_filter.reset();
    return c;
  }
  /// s: trocar_feedforward_filter, or its default for the noise.
  double trocarFeedforwardFilter() const {
    return trocar_feedforward_filter.value_or(incisionReadingNoisy() ? 2.0 * trocar_filter
                                                                     : trocar_filter);
  }
};
/// `disturbance.trocar_motion:` sinusoidal motion of the trocar mount's anchor, in the trocar
/// frame: a(t) = amplitude * sin(2 pi frequency t + phase) (dynamic mode).
struct TrocarMotionConfig {
  Eigen::Vector3d amplitude{0.0, 0.0, 0.0};  // m, trocar frame, each |.| <= 0.05
  double frequency{0.25};                    // Hz, (0, 5]
  double phase{0.0};                         // rad
  bool active() const { return !amplitude.isZero(0.0); }
};
/// `disturbance:` section: what the patient and the registration do to the run.
struct DisturbanceConfig {
  TrocarMotionConfig trocar_motion;
  Eigen::Vector3d registration_error{0.0, 0.0, 0.0};  // m, trocar frame: estimate - true (|.| <= 0.05)
};

/// `physics:` section (dynamic mode only).
struct PhysicsConfig {
  double timestep{0.001};  // s, MuJoCo step; control.period must be a whole number of steps
  // implicitfast: implicit in damping and servo kv (rcmsim's step); implicit: MuJoCo's own
  PhysicsIntegrator integrator{PhysicsIntegrator::kImplicitFast};
  // rad/s, bandwidth of every joint's velocity servo: kv_i = servo_bandwidth * M_ii(initial_q);
  // 2000 rad/s is a 0.5 ms time constant, so that a servo settles within a 1 ms control period
  // (docs/robots.md); in (0, 10 / timestep]
  double servo_bandwidth{2000.0};
  // steps each physics step that starts with the shaft at the trocar ring is split into
  // (sim::DynamicPlant); 1: none
  int contact_substeps{2};
};

/// A rigid placement {xyz, rpy}: translation (m) and URDF-convention roll-pitch-yaw (rad,
/// R = Rz(yaw) Ry(pitch) Rx(roll)).
struct PoseConfig {
  Eigen::Vector3d xyz{Eigen::Vector3d::Zero()};  // m
  Eigen::Vector3d rpy{Eigen::Vector3d::Zero()};  // rad
  Eigen::Isometry3d isometry() const;
  bool isIdentity() const { return xyz.isZero(0.0) && rpy.isZero(0.0); }
};

/// `robot:` section. Lists have one entry per moving joint of the URDF's chain, base to tip.
struct RobotConfig {
  std::string urdf;           // as written (relative to the scenario file); empty: shipped Panda
  std::string urdf_resolved;  // the path the run reads (empty: <model dir>/arm.urdf)
  std::string base_link;      // empty: the URDF's root link
  std::string tip_link;       // empty: the end of the single chain of moving joints
  std::vector<std::string> package_path;           // folders for package:// URIs, as written
  std::vector<std::string> package_path_resolved;  // relative to the scenario file
  PoseConfig base_pose;       // the base link's pose in the world
  bool initial_q_auto{false};  // robot.initial_q: auto (the default when robot.urdf is set)
  control::JointVector initial_q{
      (control::JointVector(7) << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8).finished()};  // rad
  // robot.limits: joint command limits (the velocity limits come from the URDF). The shipped
  // Panda defaults to Franka's published figures; with robot.urdf set and a list not given it
  // is empty, and the run derives it from the URDF's velocity limits (docs/robots.md)
  control::JointVector acceleration_limits{
      (control::JointVector(7) << 15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0).finished()};  // rad/s^2
  control::JointVector jerk_limits{
      (control::JointVector(7) << 7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0)
          .finished()};  // rad/s^3
  // N m, Coulomb friction added to the URDF's, per joint (dynamic mode; a number for every joint
  // or a list, each in [0, 50]); a number is kept in joint_friction_all, a list here
  control::JointVector joint_friction;
  double joint_friction_all{0.0};

  /// The friction of each of `dof` joints (N m).
  control::JointVector jointFriction(int dof) const;
  /// True when any joint has friction.
  bool hasJointFriction() const { return joint_friction_all != 0.0 || !joint_friction.isZero(0.0); }
};

/// `tool:` section: the straight rigid tool along the mount frame's +z.
struct ToolConfig {
  double length{0.20};   // m, mount origin to tip (> 0)
  double radius{0.003};  // m, shaft radius (> 0, < length)
  PoseConfig mount;      // the mount frame in the tip link's frame; the shaft runs along its +z
};

/// `trocar:` section: the incision point and the compliant trocar mount.
struct TrocarConfig {
  Eigen::Vector3d position{0.55, 0.0, 0.25};  // m, world: the nominal incision point
  Eigen::Vector3d normal{0.0, 0.0, 1.0};      // 1, world: outward tissue normal (unit after load)
  double stiffness{500.0};                    // N/m, lateral mount stiffness (> 0)
  double damping{5.0};                        // N s/m, lateral mount damping (>= 0)
  double clearance{5.0e-4};                   // m, radial gap ring-to-shaft (>= 0)
  std::optional<double> normal_stiffness;     // N/m, along the normal; unset: = stiffness
  std::optional<double> normal_damping;       // N s/m, along the normal; unset: = damping

  /// Stiffness along the normal (N/m): normal_stiffness when set, else the lateral stiffness.
  double normalStiffness() const { return normal_stiffness.value_or(stiffness); }
  /// Damping along the normal (N s/m): normal_damping when set, else the lateral damping.
  double normalDamping() const { return normal_damping.value_or(damping); }
};

/// `watchdog:` section: limits that abort a run (exit code 3).
struct WatchdogConfig {
  double rcm_error_limit{2.0e-3};  // m, abort when the RCM error exceeds this (> 0)
  double trocar_force_limit{5.0};  // N, abort when the trocar force exceeds this (> 0)
  // s, abort when the approach brings the tip no nearer the incision (by 1 % of its nearest so
  // far) within this long (0: off)
  double approach_stall_time{10.0};
};

/// `output.free_camera:` the camera used when output.camera is free.
struct FreeCameraConfig {
  Eigen::Vector3d lookat{0.55, 0.0, 0.25};  // m, world point the camera looks at
  double distance{0.8};                     // m, camera distance from lookat (> 0)
  double azimuth{135.0};                    // deg, about world z
  double elevation{-25.0};                  // deg, in [-90, 90]
};

/// `output:` section.
struct OutputConfig {
  bool video{false};                         // write an MP4 video (needs ffmpeg)
  bool plots{true};                          // write PNG plots
  int width{640};                            // px, video width (even, 16..4096)
  int height{480};                           // px, video height (even, 16..4096)
  int fps{30};                               // frames per simulated second (1..240)
  CameraView camera{CameraView::kOverview};  // overview | incision | free
  FreeCameraConfig free_camera;              // used when camera is free
  bool side_by_side{false};                  // overview and incision views side by side
  int log_every{1};                          // control steps per CSV row (>= 1)
};

/// Keys of `path.type: helix` and `path.type: circle` (trocar frame, m). Generated points: the
/// origin, (0,0,-entry_depth), a radial lead-in to (radius,0,-entry_depth), then `turns` turns
/// about the z_R axis at `points_per_turn` points per turn, descending by `pitch` per turn (helix)
/// or level (circle, pitch 0).
struct HelixConfig {
  double entry_depth{0.005};  // m, straight entry along -z before the helix (> 0)
  double radius{0.005};       // m, helix radius (> 0)
  double pitch{0.005};        // m per turn, descent per turn (> 0; helix only)
  double turns{2.0};          // 1, number of turns (> 0)
  int points_per_turn{64};    // 1, polyline points per turn (>= 3)
};

/// `path:` section: the reference path of the tool tip. Paths begin at the incision point.
struct PathConfig {
  PathFrame frame{PathFrame::kTrocar};  // trocar | world
  PathType type{PathType::kPolyline};   // polyline | helix | circle | csv
  double corner_radius{0.0};            // m, round every corner with an arc of this radius (>= 0)
  std::vector<Eigen::Vector3d> points;  // m, in `frame`: polyline points, or the rows of the CSV
  HelixConfig helix;                    // helix / circle parameters
  std::string file;                     // csv: as written (relative to the scenario's folder)
  std::string file_resolved;            // csv: the path that was read
};

/// `expect:` section: optional thresholds a run must meet (exit code 4 when one fails).
struct ExpectConfig {
  std::optional<double> rcm_error_max;      // m
  std::optional<double> rcm_error_rms;      // m
  std::optional<double> path_error_rms;     // m
  std::optional<double> path_error_std;     // m
  std::optional<double> path_error_max;     // m
  std::optional<double> trocar_force_max;   // N
  std::optional<double> rcm_error_trocar_max;  // m, the trocar's own centre to the axis (dynamic)
  std::optional<double> path_progress_min;  // 1, fraction of the path length in [0, 1]
  std::optional<bool> admissible;           // the command respected every limit (true)
  std::optional<double> rcm_drift_slope_max;  // m/s, least-squares slope of the RCM error
  std::optional<double> rcm_drift_ratio_max;  // 1, RMS last tenth / RMS first tenth
  std::optional<double> clearance_min;      // m, the smallest clearance to patient and table
};

/// `patient:` section: an operating table and the patient's abdomen on it (docs/patient.md).
/// Frame P: the centre of the abdomen's base on the table top, z up, x across the table, y along
/// it; placed relative to the arm's base (robot.base_pose), so that port and arm placement can be
/// swept. With `enabled`, trocar.position is the abdomen's surface point above `port`, and
/// trocar.normal its surface normal unless the file gives one.
struct PatientConfig {
  bool enabled{false};  // off: the tissue plate alone, as before
  PoseConfig pose{Eigen::Vector3d(0.55, 0.0, 0.13), Eigen::Vector3d::Zero()};  // P in the base frame
  Eigen::Vector3d table_size{0.6, 1.9, 0.13};   // m, the table box in P (z: from its top down)
  Eigen::Vector2d table_offset{0.0, 0.0};       // m, P: the table top's centre (x, y)
  Eigen::Vector3d abdomen_size{0.16, 0.2, 0.12};  // m, the abdomen's semi-axes in P
  Eigen::Vector2d port{0.0, 0.0};               // m, P: the port's (x, y) on the abdomen
  double port_exclusion{0.05};                  // m, the tool's clearance ignores its shaft
                                                // this close above the incision (the trocar's
                                                // cannula and housing outside the skin)
};

/// One simulation run. Every field has its default; only `path` is required in a file.
struct Scenario {
  std::string name{"unnamed"};  // file-name token [A-Za-z0-9_.-]+, used in output names
  Mode mode{Mode::kDynamic};    // kinematic | dynamic
  KinematicConfig kinematic;
  double duration{60.0};  // s, upper bound; the run ends earlier at the path's end (> 0)
  ControlConfig control;
  PhysicsConfig physics;
  RobotConfig robot;
  ToolConfig tool;
  TrocarConfig trocar;
  PathConfig path;
  WatchdogConfig watchdog;
  OutputConfig output;
  ExpectConfig expect;
  SensingConfig sensing;
  DisturbanceConfig disturbance;
  PatientConfig patient;
  int seed{1};  // every random draw of the run (sensing noise) comes from this seed (>= 0)

  std::string source{"<scenario>"};      // file the scenario came from (for messages)
  std::vector<ParamOverride> overrides;  // --param overrides applied on top of the file

  /// Checks every value range and the cross-field rules (gain times period, physics step, path
  /// geometry via pathPointsWorld()); throws ScenarioError naming `source`, the key path, the value
  /// and what was expected. Arm-dependent checks are in validateAgainstArm().
  void validate() const;

  /// The tool as the control core sees it (axis along the flange z-axis).
  control::ToolModel toolModel() const;
};

/// Hz: the breathing rate the incision estimate assumes: sensing.ventilator_rate, else the
/// breathing frequency of disturbance.trocar_motion (0: no breath model).
double ventilatorRate(const Scenario& s);
/// True when the incision estimate uses the breath model (control::PeriodicIncisionEstimator):
/// `measured`, a noisy reading (trocar or wrist) and a ventilator rate > 0. Without noise the
/// short polynomial tracker follows everything; with noise the breath model can average longer
/// without lagging the breath (docs/disturbances.md).
bool usesBreathModel(const Scenario& s);

/// The patient's geometry in the world: patient.pose after robot.base_pose (whether or not
/// patient.enabled).
control::PatientGeometry patientGeometry(const Scenario& s);

/// The YAML spelling of an enum value ("kinematic", "pose", "analytic", "trocar", "helix", ...).
const char* toString(Mode v);
const char* toString(KinematicIntegration v);
const char* toString(NullspaceMethod v);
const char* toString(PhysicsIntegrator v);
const char* toString(IncisionEstimate v);
const char* toString(PathFrame v);
const char* toString(PathType v);
const char* toString(CameraView v);

}  // namespace rcmsim::scenario
