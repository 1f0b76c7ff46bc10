#include "rcmsim/run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "rcmsim/control/command_monitor.hpp"
#include "rcmsim/control/incision_estimator.hpp"
#include "rcmsim/control/joint_state_filter.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/control/periodic_incision_estimator.hpp"
#include "rcmsim/control/rcm_metrics.hpp"
#include "rcmsim/control/trocar_frame.hpp"
#include "rcmsim/run/delay_line.hpp"
#include "rcmsim/run/drift_series.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/sensor_noise.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/sim/world_layout.hpp"

namespace rcmsim::run {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

enum class Stage { kRunning, kStopping, kDone };

}  // namespace

// everything one episode changes: reset() builds a new one
struct Simulation::Episode {
  Episode(const scenario::Scenario& s, const control::CommandLimits& limits, int seed,
          const Eigen::Vector3d& p_W_trocar0, int dof)
      : monitor(limits, s.control.period),
        rcm_drift(s.control.period),
        path_drift(s.control.period),
        estimator(s.control.period,
                  scenario::tracksIncision(s.control.incision_estimate)
                      ? s.sensing.trocar_filter
                      : 4.0 * s.control.period,
                  s.control.incision_estimate == scenario::IncisionEstimate::kMeasured
                      ? control::IncisionEstimator::Order::ConstantAcceleration
                      : control::IncisionEstimator::Order::ConstantVelocity),
        trocar_reading(static_cast<int>(std::lround(s.sensing.trocar_delay / s.control.period)),
                       p_W_trocar0),
        joint_noise(static_cast<std::uint64_t>(seed), SensorNoise::kJoints),
        trocar_noise(static_cast<std::uint64_t>(seed), SensorNoise::kTrocar),
        force_noise(static_cast<std::uint64_t>(seed), SensorNoise::kWristForce),
        late_qd(s.sensing.command_delay, control::JointVector::Zero(dof)),
        late_twist(s.sensing.command_delay, control::Twist::Zero()),
        joint_filter(s.control.period, s.sensing.jointFilterCutoff()),
        feedforward(s.control.period,
                    s.control.incision_estimate == scenario::IncisionEstimate::kMeasured
                        ? s.sensing.trocarFeedforwardFilter()
                        : 4.0 * s.control.period,
                    control::IncisionEstimator::Order::ConstantAcceleration),
        breath(s.control.period,
               scenario::usesBreathModel(s) ? s.sensing.breathing_filter : 4.0 * s.control.period,
               scenario::usesBreathModel(s) ? scenario::ventilatorRate(s) : 1.0),
        qd_applied(control::JointVector::Zero(dof)) {}

  RunMetrics m;
  control::CommandMonitor monitor;
  DriftSeries rcm_drift, path_drift;
  control::IncisionEstimator estimator;
  DelayLine<Eigen::Vector3d> trocar_reading;
  SensorNoise joint_noise, trocar_noise, force_noise;
  DelayLine<control::JointVector> late_qd;
  DelayLine<control::Twist> late_twist;
  control::JointStateFilter joint_filter;
  control::IncisionEstimator feedforward;  // measured, noisy: the tracker fed forward
  control::PeriodicIncisionEstimator breath;  // measured, noisy, a ventilator rate: the estimate
  Eigen::Vector3d f_W_filtered{Eigen::Vector3d::Zero()};  // N, the wrist force, low-passed
  control::JointVector qd_applied;  // rad/s, what the plant moved by over the last period
  control::JointMatrix servo_lag;   // s, the servos' lag Kv^-1 M (control.servo_lead)
  sim::ClearanceMeasurement clearance;  // this step's, with a patient
  int clearance_min_part{-1};       // the part of the run's smallest clearance
  control::ControlStepResult res;
  control::JointVector q, q_sensed;
  control::KinematicsData true_kin;
  Eigen::Vector3d p_WR_nominal{Eigen::Vector3d::Zero()};
  control::Controller* active{nullptr};  // the controller of this episode (first step)
  Stage stage{Stage::kRunning};
  bool has_sample{false};
  bool observed{false};  // step k's observation is made, its command not yet given
  Observation obs{};
  bool in_insertion{false};
  double t_insertion_start{0.0};
  long long k_insertion_start{0};  // its step
  long long k{-1};
  double t{0.0};
  long long settle_steps{0};
  long long stall_ref_k{0};     // the approach's stall watchdog: the step of its nearest
  double stall_ref_d{kNaN};     // m, tip-to-incision distance (1 % steps nearer)
  long long stop_steps{0};
  // a push from outside (a viewer's mouse): the wrench the plant applies from the next step
  Eigen::Matrix<double, 6, 1> push_W{Eigen::Matrix<double, 6, 1>::Zero()};
  double push_applied_n{0.0};  // N, the force that acted over the last period
  bool push_applied{false};    // a wrench (force or torque) acted over it
  bool pushed_before{false};   // a force acted over the period before that
  bool wall_started{false};
  Clock::time_point wall_start{}, wall_end{};
  Clock::duration plant_time{0}, controller_time{0};
};

Simulation::Simulation(const scenario::Scenario& s, const std::string& model_dir,
                       sim::MjModelShared world, const ControllerFactory& factory,
                       std::shared_ptr<const RobotSetup> robot)
    : scenario_(s), model_dir_(model_dir.empty() ? findModelDir() : model_dir),
      robot_(std::move(robot)), world_(std::move(world)) {
  // the arm, checked against the scenario (joint lists, limits, reach)
  if (!robot_) robot_ = std::make_shared<const RobotSetup>(setupRobot(scenario_, model_dir_));
  arm_ = robot_->arm;
  tool_ = scenario_.toolModel();

  // the controller on the reference path, and the scorer of outside commands
  control::Path path(scenario::pathPointsWorld(scenario_));
  const control::ControllerConfig cfg = controllerConfigFor(scenario_, *robot_);
  cfg.validate();
  const ControllerContext context{arm_, tool_, path, scenario_.trocar.position, cfg};
  controller_ = factory ? factory(context) : makeController(context);
  if (!controller_) throw std::invalid_argument("controller factory returned no controller");
  commanded_ = std::make_unique<control::CommandedController>(arm_, tool_, path,
                                                              scenario_.trocar.position, cfg);

  // the world
  const double period = scenario_.control.period;
  if (scenario_.mode == scenario::Mode::kDynamic) {
    sim::TrocarMotion motion;
    motion.amplitude_R = scenario_.disturbance.trocar_motion.amplitude;
    motion.frequency_hz = scenario_.disturbance.trocar_motion.frequency;
    motion.phase_rad = scenario_.disturbance.trocar_motion.phase;
    plant_ = makeDynamicPlant(worldModel(), period,
                              scenario_.physics.integrator == scenario::PhysicsIntegrator::kImplicit
                                  ? sim::Integrator::kImplicit
                                  : sim::Integrator::kImplicitFast,
                              motion, scenario_.physics.contact_substeps);
  } else {
    plant_ = makeKinematicPlant(
        arm_,
        scenario_.kinematic.integration == scenario::KinematicIntegration::kJoint
            ? control::PlantMode::Joint
            : control::PlantMode::Pose,
        period, scenario_.trocar.position);
  }

  // what the controller senses (docs/disturbances.md); the metrics are measured against the
  // true state, which differs from the controller's view only when one of these is on
  const Eigen::Matrix3d R_WR = control::trocarFrameWorld(s.trocar.position, s.trocar.normal).linear();
  registration_W_ = R_WR * s.disturbance.registration_error;
  // the compliance the measured estimate assumes of the wall (m/N, world)
  const double k_scale = s.sensing.wall_stiffness_scale;
  wall_compliance_W_ = R_WR *
                       Eigen::Vector3d(1.0 / (k_scale * s.trocar.stiffness),
                                       1.0 / (k_scale * s.trocar.stiffness),
                                       1.0 / (k_scale * s.trocar.normalStiffness()))
                           .asDiagonal() *
                       R_WR.transpose();
  force_filter_gain_ = s.control.period / (s.sensing.wrist_force_filter + s.control.period);
  breath_model_ = scenario::usesBreathModel(s);
  separate_feedforward_ = !breath_model_ && s.control.incision_estimate == scenario::IncisionEstimate::kMeasured &&
                          s.sensing.trocarFeedforwardFilter() != s.sensing.trocar_filter;
  need_truth_ = scenario::tracksIncision(s.control.incision_estimate) ||
                !registration_W_.isZero(0.0) || s.disturbance.trocar_motion.active() ||
                s.sensing.joint_noise_std > 0.0 || s.sensing.jointFilterCutoff() > 0.0;
  // the clearance to the patient and table (docs/patient.md), measured in both modes
  if (s.patient.enabled) {
    const sim::MjModelShared world_model = worldModel();
    clearance_ = std::make_unique<sim::ClearanceMonitor>(
        world_model.get(), sim::resolveWorldLayout(world_model.get()), scenario::patientGeometry(s),
        s.patient.port_exclusion);
  }
  setMaxSimTime(std::nullopt);
  reset();
}

Simulation::~Simulation() = default;

sim::MjModelShared Simulation::worldModel() {
  if (!world_) {
    world_ = sim::MjModelShared(loadScenarioWorld(model_dir_ + "/world.xml.in", scenario_, *robot_));
  }
  return world_;
}

void Simulation::setMaxSimTime(std::optional<double> t_s) {
  t_end_ = t_s ? std::min(*t_s, scenario_.duration) : scenario_.duration;
  // the last step index whose time is <= t_end (a tiny slack absorbs rounding of t_end/period)
  last_step_ = static_cast<long long>(std::floor(t_end_ / scenario_.control.period + 1e-9));
}

void Simulation::reset(std::optional<int> seed) {
  const scenario::Scenario& s = scenario_;
  // checked before anything is reset, so that a refused reset leaves the episode as it was
  if (seed && *seed < 0) {
    throw std::invalid_argument("Simulation::reset: seed " + std::to_string(*seed) +
                                " must be an integer >= 0 (as the scenario's seed)");
  }
  plant_->reset(robot_->initial_q);
  controller_->reset();
  commanded_->reset();
  const int episode_seed = seed ? *seed : s.seed;
  ep_ = std::make_unique<Episode>(s, controller_->config().limits, episode_seed,
                                  plant_->trocarCentreWorld(), arm_.dof);
  RunMetrics& m = ep_->m;
  m.scenario = s.name;
  m.mode = scenario::toString(s.mode);
  m.integration = plant_->hasTrocar()
                      ? std::string("mujoco-") + scenario::toString(s.physics.integrator)
                      : std::string(scenario::toString(s.kinematic.integration));
  m.has_trocar = plant_->hasTrocar();
  m.limits_mode = control::toString(s.control.limit_mode);
  m.seed = episode_seed;
  m.robot.name = robot_->description.name;
  m.robot.urdf = robot_->urdf_path;
  m.robot.dof = arm_.dof;
  m.robot.tip_link = robot_->description.tip_link;
  m.end_reason = "duration";
  m.controller = controller_->name();
  m.clearance.measured = clearance_ != nullptr;
  if (clearance_) clearance_->resetPartMinima();
  m.clearance.min_m = std::numeric_limits<double>::infinity();
  ep_->p_WR_nominal = s.trocar.position;
  ep_->obs.q = &ep_->q_sensed;
  sample_ = StepSample{};
  sample_.belief.control = &ep_->res;
  sample_.belief.q = &ep_->q_sensed;
  sample_.truth.q = &ep_->q;
  sample_.truth.clearance = clearance_ ? &ep_->clearance.nearest : nullptr;
  sample_.plant = plant_->dynamic();
}

bool Simulation::hasSample() const { return ep_->has_sample; }
bool Simulation::done() const { return ep_->stage == Stage::kDone; }
double Simulation::time() const { return ep_->t; }

void Simulation::begin(control::Controller& c) {
  Episode& e = *ep_;
  e.active = &c;
  e.m.controller = c.name();
  e.p_WR_nominal = c.nominalIncisionPoint();
  // a registration error without a tracker: the controller's incision point is off by it
  if (!scenario::tracksIncision(scenario_.control.incision_estimate) &&
      !registration_W_.isZero(0.0)) {
    c.setIncisionEstimate(e.p_WR_nominal + registration_W_, Eigen::Vector3d::Zero());
  }
  e.wall_started = true;
  e.wall_start = Clock::now();
}

bool Simulation::step() { return advance(*controller_); }

bool Simulation::step(const control::JointVector& qd_cmd) {
  commanded_->setCommand(qd_cmd);
  return advance(*commanded_);
}

void Simulation::sense() {
  // the joints as read (noise, filter) and the tracked trocar's reading, trocar_delay late and
  // noisy, offset by the registration
  Episode& e = *ep_;
  const scenario::Scenario& s = scenario_;
  e.q = plant_->q();
  e.q_sensed = e.q;
  if (s.sensing.joint_noise_std > 0.0) {
    for (int i = 0; i < arm_.dof; ++i) e.q_sensed[i] += e.joint_noise.draw(s.sensing.joint_noise_std);
  }
  if (scenario::tracksIncision(s.control.incision_estimate)) {
    Eigen::Vector3d p_W = plant_->trocarCentreWorld();
    if (s.control.incision_estimate == scenario::IncisionEstimate::kMeasured) {
      // the wall's springs hold the trocar at the incision less their stretch: the force the
      // tool puts on the ring (the wrist sensor's reading, reversed) over the wall's stiffness
      Eigen::Vector3d f_W = plant_->trocarForceWorld();
      for (int i = 0; i < 3; ++i) f_W[i] += e.force_noise.draw(s.sensing.wrist_force_noise_std);
      // low-passed: the ring's contact is a train of impulses that its mass and the wall's
      // springs average; the reading's spikes are not the wall's stretch
      if (e.k <= 0) e.f_W_filtered = f_W;
      e.f_W_filtered += force_filter_gain_ * (f_W - e.f_W_filtered);
      p_W -= wall_compliance_W_ * e.f_W_filtered;
    }
    Eigen::Vector3d z_W = e.trocar_reading.push(p_W);
    for (int i = 0; i < 3; ++i) z_W[i] += e.trocar_noise.draw(s.sensing.trocar_noise_std);
    if (breath_model_) {
      // a noisy reading of a breathing patient: the estimate with the breath model averages
      // the noise over breathing_filter without lagging the breath (docs/disturbances.md)
      e.breath.update(z_W + registration_W_);
      e.obs.p_WR = e.breath.position();
      e.obs.v_WR = e.breath.velocity();
    } else {
      e.estimator.update(z_W + registration_W_);
      e.obs.p_WR = e.estimator.position();
      e.obs.v_WR = e.estimator.velocity();
    }
    if (separate_feedforward_) {
      // a slower tracker of the same readings: its velocity carries less of their noise into
      // the command, the pivot stays the faster one's
      e.feedforward.update(z_W + registration_W_);
      e.obs.v_WR = e.feedforward.velocity();
    }
  } else {
    e.obs.p_WR = e.p_WR_nominal + registration_W_;
    e.obs.v_WR.setZero();
  }
  if (s.sensing.jointFilterCutoff() > 0.0) {
    e.q_sensed = e.joint_filter.update(e.q_sensed, e.qd_applied);
  }
  if (sim::DynamicPlant* dp = plant_->dynamic()) {
    // the robot's model at the joints the step starts from
    dp->servoLag(e.servo_lag);
    e.obs.servo_lag = &e.servo_lag;
  }
  e.obs.k = e.k;
  e.obs.t_s = e.t;
}

bool Simulation::observe() {
  Episode& e = *ep_;
  if (e.stage == Stage::kDone) throw std::logic_error("Simulation: step after done(); reset() first");
  if (e.observed || e.stage == Stage::kStopping) return true;
  const double period = scenario_.control.period;
  // the plant moves by one period under the last command, command_delay periods late (timed:
  // the physics share of the loop)
  if (e.k >= 0) {
    const auto plant_start = Clock::now();
    e.qd_applied = e.late_qd.push(e.res.qd_cmd);
    e.push_applied_n = e.push_W.head<3>().norm();
    e.push_applied = !e.push_W.isZero(0.0);
    const sim::StepStatus st = plant_->step(e.qd_applied, e.late_twist.push(e.res.twist_E));
    e.plant_time += Clock::now() - plant_start;
    if (st != sim::StepStatus::kOk) {
      e.m.abort_reason = plant_->failure(st, e.t);
      ++e.k;
      e.t = static_cast<double>(e.k) * period;
      finish();
      return false;
    }
  }
  ++e.k;
  e.t = static_cast<double>(e.k) * period;
  sense();
  e.observed = true;
  return true;
}

const Observation& Simulation::observation() {
  observe();
  return ep_->obs;
}

bool Simulation::advance(control::Controller& c) {
  Episode& e = *ep_;
  if (e.stage == Stage::kDone) throw std::logic_error("Simulation: step after done(); reset() first");
  if (e.active == nullptr) begin(c);
  if (e.active != &c) {
    throw std::logic_error("Simulation: step() and step(qd_cmd) cannot be mixed in one episode");
  }
  if (e.stage == Stage::kStopping) return stopStep();
  if (!observe()) return false;
  e.observed = false;
  if (scenario::tracksIncision(scenario_.control.incision_estimate)) {
    c.setIncisionEstimate(e.obs.p_WR, e.obs.v_WR);
  }
  if (e.obs.servo_lag) c.setServoLag(*e.obs.servo_lag);
  if (clearance_) {
    // the clearance at the joints the step starts from; the controller reads it (the robot's
    // own model of itself and of the registered patient)
    measureClearance();
    control::ClearanceReading r;
    const sim::ClearanceSample& near = e.clearance.nearest_arm;
    r.valid = std::isfinite(near.distance_m);
    r.distance_m = near.distance_m;
    r.moved_by = near.moved_by;
    r.p_W = near.p_W_part;
    r.n_W = near.n_W;
    c.setClearance(r);
  }
  const auto controller_start = Clock::now();
  c.step(e.q_sensed, e.res);
  e.controller_time += Clock::now() - controller_start;
  if (!e.res.qd_cmd.allFinite() || !e.res.twist_E.allFinite()) {
    // a controller that breaks its contract: the run ends at the last state every output
    // holds, and the command is never applied
    char bad[160];
    std::snprintf(bad, sizeof bad, "controller %s: non-finite command at t = %.3f s", c.name(), e.t);
    e.m.abort_reason = bad;
    finish();
    return false;
  }
  e.monitor.add(e.res.qd_cmd);
  if (e.res.limited) ++e.m.limited_steps;

  // phase bookkeeping: the approach ends the first step the controller is in insertion
  if (!e.in_insertion && e.res.phase != control::Phase::Approach) {
    e.in_insertion = true;
    e.t_insertion_start = e.t;
    e.k_insertion_start = e.k;
    e.m.reached_insertion = true;
    e.m.approach_duration_s = e.t;
    e.m.approach_final_tip_to_incision_m = e.res.tip_to_incision_m;  // as the controller saw it
  }
  measureTruth(need_truth_);
  accumulate();
  e.has_sample = true;
  sample_.k = e.k;
  sample_.t_s = e.t;
  sample_.stopping = false;
  sample_.belief.p_WR = c.incisionPoint();
  checkEnd();
  return true;
}

void Simulation::measureTruth(bool by_kinematics) {
  Episode& e = *ep_;
  Truth& tr = sample_.truth;
  const control::ControlStepResult& res = e.res;
  if (by_kinematics) {
    // the true joints, the incision where it is now, and the path rigid with it
    tr.p_WR = plant_->incisionNow();
    control::forwardKinematics(arm_, e.q, e.true_kin);
    tr.p_WT = e.true_kin.X_WF * tool_.p_FT();
    tr.a_W = e.true_kin.X_WF.linear() * tool_.axis_F;
    tr.rcm_error_m = control::rcmError(tr.p_WR, tr.p_WT, tr.a_W);
    tr.tip_to_incision_m = (tr.p_WT - tr.p_WR).norm();
    tr.path_error_m =
        e.in_insertion ? e.active->pathDistance(tr.p_WT - (tr.p_WR - e.p_WR_nominal)) : kNaN;
    tr.incision_estimate_error_m = (e.active->incisionPoint() - tr.p_WR).norm();
  } else {
    // nothing disturbs the controller's view: it is the truth
    tr.p_WR = e.p_WR_nominal;
    tr.p_WT = res.p_WT;
    tr.a_W = res.a_W;
    tr.rcm_error_m = res.rcm_error_m;
    tr.tip_to_incision_m = res.tip_to_incision_m;
    tr.path_error_m = e.in_insertion ? res.path_error_m : kNaN;
    tr.incision_estimate_error_m = 0.0;
  }
  // the trocar's own centre (pushed by the tool's contact, moving with the mount) to the axis
  tr.rcm_error_trocar_m =
      plant_->hasTrocar() ? control::rcmError(plant_->trocarCentreWorld(), tr.p_WT, tr.a_W) : kNaN;
  tr.trocar_force_n = plant_->trocarForce();
  tr.trocar_displacement_m = plant_->trocarDisplacement();
  tr.trocar_q = plant_->trocarJoints();
  // a push from outside: the force that acted over the period to t, and each new push counted
  tr.perturbation_n = e.push_applied_n;
  if (e.push_applied) {
    if (!e.pushed_before) ++e.m.perturbations;
    e.m.perturbation_time_s += scenario_.control.period;
  }
  e.pushed_before = e.push_applied;
}

void Simulation::measureClearance() {
  Episode& e = *ep_;
  // every part's own minimum at 100 Hz (its distance to within what it moves in 10 ms), the
  // nearest pair every step
  clearance_->measure(e.q, plant_->incisionNow(), e.clearance, e.k % 10 == 0, e.t);
  RunMetrics::Clearance& c = e.m.clearance;
  const sim::ClearanceSample& near = e.clearance.nearest;
  if (near.distance_m < c.min_m) {
    c.min_m = near.distance_m;
    c.t_s = e.t;
    e.clearance_min_part = near.part;
    c.body = control::toString(near.body);  // a literal: short-string storage
  }
}

void Simulation::accumulate() {
  // the steps that settle the arm after the path's end are recorded and their commands
  // measured, but they are not part of the insertion's statistics
  Episode& e = *ep_;
  RunMetrics& m = e.m;
  const Truth& tr = sample_.truth;
  if (e.in_insertion && e.settle_steps == 0) {
    m.rcm_error_m.add(tr.rcm_error_m);
    m.path_error_m.add(tr.path_error_m);
    m.incision_estimate_error_m.add(tr.incision_estimate_error_m);
    e.rcm_drift.add(tr.rcm_error_m);
    e.path_drift.add(tr.path_error_m);
    if (plant_->hasTrocar()) {
      m.rcm_error_trocar_m.add(tr.rcm_error_trocar_m);
      m.trocar_force_n.add(tr.trocar_force_n);
      m.trocar_displacement_m.add(tr.trocar_displacement_m);
    }
  }
  m.path_progress = e.res.path_progress;
  if (!e.in_insertion) m.approach_final_tip_to_incision_m = tr.tip_to_incision_m;  // so far
}

bool Simulation::approachStalled() {
  // the nearest the tip has come so far: a stall is approach_stall_time without coming 1 %
  // nearer than that (while still beyond the approach tolerance)
  Episode& e = *ep_;
  const double window = scenario_.watchdog.approach_stall_time;
  if (!(window > 0.0)) return false;
  const double d = e.res.tip_to_incision_m;
  if (!std::isfinite(e.stall_ref_d) || d < 0.99 * e.stall_ref_d) {
    e.stall_ref_k = e.k;
    e.stall_ref_d = d;
    return false;
  }
  return static_cast<double>(e.k - e.stall_ref_k) * scenario_.control.period >= window - 1e-12 &&
         d > scenario_.control.approach_tolerance;
}

void Simulation::checkEnd() {
  // the watchdog, on the state at t
  Episode& e = *ep_;
  const scenario::Scenario& s = scenario_;
  const Truth& tr = sample_.truth;
  char why[384];
  const char* trip = nullptr;
  if (tr.clearance != nullptr && tr.clearance->distance_m < 0.0) {
    // a link inside the patient or the table
    const auto& names = clearance_->partNames();
    const int part = tr.clearance->part;
    std::snprintf(why, sizeof why,
                  "clearance: %s '%s' is inside the %s (%.3g m deep) at t = %.3f s",
                  part < static_cast<int>(names.size()) - 2 ? "link" : "part",
                  part >= 0 ? names[static_cast<std::size_t>(part)].c_str() : "?",
                  control::toString(tr.clearance->body), -tr.clearance->distance_m, e.t);
    trip = why;
  } else if (!e.in_insertion && approachStalled()) {
    std::snprintf(why, sizeof why,
                  "watchdog: the approach stalled: the tip is %.3g m from the controller's incision point and "
                  "came no nearer in watchdog.approach_stall_time %.3g s (trocar force %.3g N) "
                  "at t = %.3f s: the tip is blocked, or the incision is not where the "
                  "controller has it",
                  e.res.tip_to_incision_m, s.watchdog.approach_stall_time,
                  plant_->hasTrocar() ? tr.trocar_force_n : 0.0, e.t);
    trip = why;
  } else if (e.in_insertion && !(tr.rcm_error_m <= s.watchdog.rcm_error_limit)) {
    std::snprintf(why, sizeof why,
                  "watchdog: RCM error %.3g m exceeds watchdog.rcm_error_limit %.3g m at t = %.3f s",
                  tr.rcm_error_m, s.watchdog.rcm_error_limit, e.t);
    trip = why;
  } else if (plant_->hasTrocar() && !(tr.trocar_force_n <= s.watchdog.trocar_force_limit)) {
    std::snprintf(why, sizeof why,
                  "watchdog: trocar force %.3g N exceeds watchdog.trocar_force_limit %.3g N at t = %.3f s",
                  tr.trocar_force_n, s.watchdog.trocar_force_limit, e.t);
    trip = why;
  }
  if (trip != nullptr) {
    e.m.abort_reason = trip;
    // a controlled stop: the arm moving at the trip is brought to rest within the limits, as a
    // robot's own stop reaction would
    if (e.active->config().limit_mode == control::LimitMode::Enforce) {
      e.stage = Stage::kStopping;
    } else {
      finish();
    }
    return;
  }
  // at the path's end the run goes on while the controller fades the path's last motion out
  // (enforce: within the limits, at most 2 s), then ends
  const double period = s.control.period;
  if (e.res.phase == control::Phase::Done &&
      (!e.active->settling() || ++e.settle_steps > static_cast<long long>(2.0 / period))) {
    e.m.end_reason = "path_end";
    finish();
    return;
  }
  if (e.k >= last_step_) finish();
}

bool Simulation::stopStep() {
  Episode& e = *ep_;
  const double period = scenario_.control.period;
  const long long max_stop = static_cast<long long>(std::ceil(2.0 / period));
  const auto plant_start = Clock::now();
  e.qd_applied = e.late_qd.push(e.res.qd_cmd);
  e.push_applied_n = e.push_W.head<3>().norm();
  e.push_applied = !e.push_W.isZero(0.0);
  const sim::StepStatus st = plant_->step(e.qd_applied, e.late_twist.push(e.res.twist_E));
  e.plant_time += Clock::now() - plant_start;
  if (st != sim::StepStatus::kOk) {
    finish();
    return false;
  }
  ++e.k;
  e.t = static_cast<double>(e.k) * period;
  const bool moving = e.active->brake(e.res);
  e.monitor.add(e.res.qd_cmd);
  if (e.res.limited) ++e.m.limited_steps;
  ++e.m.stop_steps;
  ++e.stop_steps;
  // the world during the stop; the task metrics stay those of the abort
  e.q = plant_->q();
  measureTruth(true);
  if (clearance_) measureClearance();
  e.has_sample = true;
  sample_.k = e.k;
  sample_.t_s = e.t;
  sample_.stopping = true;
  if ((!moving && e.res.qd_cmd.isZero(0.0)) || e.stop_steps >= max_stop) finish();
  return true;
}

void Simulation::setPerturbation(int body, const Eigen::Matrix<double, 6, 1>& f_W) {
  if (!plant_->setBodyWrench(body, f_W)) {
    throw std::invalid_argument(
        "Simulation: a push needs the MuJoCo world (mode: dynamic); the kinematic plant has no "
        "bodies to push");
  }
  ep_->push_W = f_W;
}

void Simulation::clearPerturbation() {
  if (ep_->push_W.isZero(0.0)) return;
  ep_->push_W.setZero();
  const int body = 1;  // any valid body: a zero wrench removes every push
  plant_->setBodyWrench(body, ep_->push_W);
}

void Simulation::abort(const std::string& reason) {
  Episode& e = *ep_;
  e.m.abort_reason = reason;
  if (e.stage != Stage::kDone) finish();
}

void Simulation::finish() {
  Episode& e = *ep_;
  e.stage = Stage::kDone;
  e.wall_end = Clock::now();
}

RunMetrics Simulation::result() const {
  const Episode& e = *ep_;
  RunMetrics m = e.m;
  const double period = scenario_.control.period;
  m.settle_steps = e.settle_steps;
  m.rcm_drift = e.rcm_drift.drift();
  m.path_drift = e.path_drift.drift();
  m.max_velocity_ratio = e.monitor.ratios().velocity;
  m.max_acceleration_ratio = e.monitor.ratios().acceleration;
  m.max_jerk_ratio = e.monitor.ratios().jerk;
  const Clock::time_point end = e.stage == Stage::kDone ? e.wall_end : Clock::now();
  m.wall_time_s = e.wall_started ? std::chrono::duration<double>(end - e.wall_start).count() : 0.0;
  m.plant_wall_time_s = std::chrono::duration<double>(e.plant_time).count();
  m.controller_wall_time_s = std::chrono::duration<double>(e.controller_time).count();
  m.control_steps = e.k + 1;
  m.sim_time_s = e.t;
  // the insertion ends at the path's end, before the settle steps
  // (0 exactly when no step of it elapsed: the difference of the times would round to +-4e-16)
  const long long insertion_steps = e.k - e.k_insertion_start - e.settle_steps;
  // from the step count: a difference of times would round differently with and without the
  // settle steps (a run driven from outside has none), for the same insertion
  m.insertion_duration_s =
      e.in_insertion && insertion_steps > 0 ? static_cast<double>(insertion_steps) * period : 0.0;
  if (m.clearance.measured && e.clearance_min_part >= 0) {
    m.clearance.link = clearance_->partNames()[static_cast<std::size_t>(e.clearance_min_part)];
    m.clearance.parts.clear();
    for (std::size_t i = 0; i < clearance_->partNames().size(); ++i) {
      const sim::ClearanceMonitor::PartMinimum& p = clearance_->partMinima()[i];
      if (!std::isfinite(p.min_m)) continue;
      m.clearance.parts.push_back({clearance_->partNames()[i], p.min_m, control::toString(p.body), p.t_s});
    }
  }
  m.completed = m.abort_reason.empty();
  if (!m.completed) m.end_reason = "abort";
  evaluateExpect(scenario_.expect, m);
  return m;
}

}  // namespace rcmsim::run
