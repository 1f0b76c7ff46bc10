// One scenario's world, sensing, controller, command limits, metrics and watchdog, stepped one
// control period at a time: the core that the command line, Python and the viewer all drive.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "rcmsim/control/commanded_controller.hpp"
#include "rcmsim/control/controller.hpp"
#include "rcmsim/run/plant.hpp"
#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/run/run_metrics.hpp"
#include "rcmsim/run/simulation_setup.hpp"
#include "rcmsim/run/step_sample.hpp"
#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::run {

/// What a controller may measure before it commands step k: the joints as read (with the
/// scenario's noise and filter) and the incision estimate it would target.
struct Observation {
  long long k{0};    ///< control step index
  double t_s{0.0};   ///< s, k * control.period
  const control::JointVector* q{nullptr};  ///< rad, the joints as read
  Eigen::Vector3d p_WR{Eigen::Vector3d::Zero()};  ///< m, world: the incision estimate
                                                  ///< (tracker, or nominal + registration)
  Eigen::Vector3d v_WR{Eigen::Vector3d::Zero()};  ///< m/s, world: its velocity (tracker)
  /// s, the servos' lag S = Kv^-1 M from the robot's model (dynamic mode; null in kinematic):
  /// the servos follow qd_d when commanded qd_d + S qdd_d (control.servo_lead)
  const control::JointMatrix* servo_lag{nullptr};
};

/// A scenario, built once and stepped one control period at a time.
///
/// Step k (t = k * control.period) is, in order: the plant advances one period under the last
/// command (not before step 0); the controller reads the joints (with `sensing` noise, filter)
/// and the incision estimate (`control.incision_estimate`, registration error, tracker) and
/// computes qd_cmd; the command is refused if it is not finite; the true state is measured
/// (StepSample::truth) and enters the metrics; the watchdog checks it (RCM error over
/// watchdog.rcm_error_limit during the insertion, trocar force over watchdog.trocar_force_limit);
/// the run ends at the path's end (once the controller has faded its last motion out, at most
/// 2 s), at min(duration, max sim time), on an abort or a failed plant step. After a watchdog
/// abort with control.limits enforce, the following steps are the controlled stop
/// (StepSample::stopping): the arm is brought to rest within the command limits, at most 2 s.
/// Commands reach the plant `sensing.command_delay` periods late. Every command, the stop's
/// included, is measured against the limits (RunMetrics::command).
///
/// step() uses the built-in controller (control.method, or a ControllerFactory's); step(qd_cmd)
/// takes the command from outside and scores it the same way (control::CommandedController:
/// the same safety net in enforce mode, the same watchdog and metrics). One episode uses one
/// of the two. Neither allocates. An outside controller reads observation() (step k's joints
/// and incision estimate: the plant has moved to t_k) and then gives step(qd_cmd) the command
/// for step k, which the plant applies from t_k on.
///
/// reset() starts a new episode: a run, reset and run again gives the same numbers to the bit.
class Simulation {
 public:
  /// Loads the arm model from `model_dir` (empty: findModelDir()) and builds controller and
  /// plant, then reset(). Throws scenario::ScenarioError, description::UrdfError, sim::WorldError
  /// or std::invalid_argument / std::runtime_error with a one-line message on bad input.
  /// `factory` (optional) builds a user's controller instead of the scenario's control.method.
  /// `robot` (optional) is the scenario's setupRobot() when the caller has it already; `world`
  /// must then come from the same setup.
  explicit Simulation(const scenario::Scenario& scenario, const std::string& model_dir = "",
                      sim::MjModelShared world = nullptr, const ControllerFactory& factory = {},
                      std::shared_ptr<const RobotSetup> robot = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Starts a new episode at t = 0: the arm at robot.initial_q at rest, the trocar at its anchor,
  /// the controller and every filter, delay and statistic at its start, the sensing noise seeded
  /// with `seed` (default: the scenario's `seed`; std::invalid_argument when < 0, the episode
  /// left as it was).
  void reset(std::optional<int> seed = std::nullopt);
  /// Ends episodes at min(duration, t_s) instead of `duration` (nullopt: duration).
  void setMaxSimTime(std::optional<double> t_s);
  /// One control step with the built-in controller. Returns true when the step recorded a
  /// sample (false: it ended the run without one: a failed plant step, a non-finite command).
  /// std::logic_error when done(), or after step(qd_cmd) in the same episode.
  bool step();
  /// One control step with the command qd_cmd (rad/s, one per joint; std::invalid_argument for
  /// another size) through the scenario's command limits. Returns as step().
  bool step(const control::JointVector& qd_cmd);
  /// Step k's observation: moves the plant on to t_k and senses (once per step), so that an
  /// outside controller can compute step k's command from it. std::logic_error when done(). A
  /// plant step that fails ends the episode here: done() is then true, the observation stale.
  const Observation& observation();
  /// The last recorded step (valid while hasSample()). Its `plant` shows the plant as it is now:
  /// at the sample's time until observation() moves it on.
  const StepSample& sample() const { return sample_; }
  /// True once a step recorded a sample in this episode.
  bool hasSample() const;
  /// True when the episode has ended (see the class comment).
  bool done() const;
  /// Pushes body `body` of the world model (a mjModel body id) with the wrench f_W (force N,
  /// then torque N m, world frame, at the body's centre of mass) over every following step until
  /// changed or cleared: a viewer's mouse push (mjv_applyPerturbForce). Each sample records the
  /// force that acted over its period (Truth::perturbation_n), and the metrics count the pushes.
  /// std::invalid_argument in kinematic mode, for a body id out of range or a non-finite wrench.
  /// reset() clears it.
  void setPerturbation(int body, const Eigen::Matrix<double, 6, 1>& f_W);
  /// Ends the push (no-op without one).
  void clearPerturbation();
  /// Ends the episode now, after the last sample, with abort_reason `reason` (an observer that
  /// failed, an interrupt, a closed window); there is no controlled stop.
  void abort(const std::string& reason);
  /// The episode's metrics so far (final once done()), with `expect` evaluated.
  RunMetrics result() const;
  /// s, the time of the last step (0 before the first).
  double time() const;
  /// s, the time at which the episode ends at the latest.
  double endTime() const { return t_end_; }

  /// The scenario.
  const scenario::Scenario& scenario() const { return scenario_; }
  /// The arm: its description, placement, start configuration and generated MJCF.
  const RobotSetup& robot() const { return *robot_; }
  /// The built-in controller.
  const control::Controller& controller() const { return *controller_; }
  /// The reference path in the world (m).
  const control::Path& path() const { return controller_->path(); }
  /// The MuJoCo world of the scenario (loaded on first use in kinematic mode).
  sim::MjModelShared worldModel();
  /// The models folder used.
  const std::string& modelDir() const { return model_dir_; }
  /// The world stepped.
  Plant& plant() { return *plant_; }
  /// The clearance monitor (null without a patient).
  const sim::ClearanceMonitor* clearanceMonitor() const { return clearance_.get(); }

 private:
  struct Episode;
  bool advance(control::Controller& controller);
  bool observe();
  void begin(control::Controller& controller);
  void sense();
  bool stopStep();
  void measureTruth(bool by_kinematics);
  void measureClearance();
  void accumulate();
  void checkEnd();
  bool approachStalled();  // the approach's stall watchdog, once per step of the approach
  void finish();

  scenario::Scenario scenario_;
  std::string model_dir_;
  std::shared_ptr<const RobotSetup> robot_;
  control::ArmModel arm_;
  control::ToolModel tool_;
  std::unique_ptr<control::Controller> controller_;
  std::unique_ptr<control::CommandedController> commanded_;
  sim::MjModelShared world_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<sim::ClearanceMonitor> clearance_;  // with a patient
  double t_end_{0.0};
  long long last_step_{0};
  bool need_truth_{false};
  Eigen::Vector3d registration_W_{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d wall_compliance_W_{Eigen::Matrix3d::Zero()};  // m/N, the measured estimate's
  double force_filter_gain_{1.0};  // 1, its wrist force low-pass, per period
  bool separate_feedforward_{false};  // its velocity from a second, slower tracker
  bool breath_model_{false};          // its estimate from the breath model (noisy, ventilated)
  std::unique_ptr<Episode> ep_;
  StepSample sample_{};
};

}  // namespace rcmsim::run
