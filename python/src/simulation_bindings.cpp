// rcmsim.Simulation: one scenario stepped from Python (reset, step(qd), result), and what a
// Python controller sees each step (Observation, Truth).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/run/run_metrics.hpp"
#include "rcmsim/run/run_outcome.hpp"

namespace rcmsim::python {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// The world's state at step k that a real robot does not measure.
struct Truth {
  Vec q;                                // rad, the true joints
  Eigen::Vector3d incision;             // m, world: where the incision is now
  double trocar_force_n{0.0};           // N (NaN in kinematic mode)
  double trocar_displacement_m{0.0};    // m (NaN in kinematic mode)
};

/// What a controller may measure before it commands step k.
struct Observation {
  long long k{0};
  double t{0.0};
  Vec q, qd;
  Eigen::Vector3d incision, incision_velocity, tip, axis;
  Mat J_flange, J_tip;  // 6 x n, world: [v; w] of the flange origin / the tool tip
  Mat servo_lag;        // n x n, s: Kv^-1 M (zeros in kinematic mode)
  double path_s{0.0}, path_distance{0.0}, path_length{0.0};
  Eigen::Vector3d path_point, path_tangent;
  Truth truth;
};

Vec toVec(const control::JointVector& v) { return Vec(v); }

}  // namespace

py::object makeObservation(run::Simulation& sim, const run::Observation& o) {
  Observation obs;
  obs.k = o.k;
  obs.t = o.t_s;
  obs.q = toVec(*o.q);
  obs.qd = toVec(sim.plant().qd());
  obs.incision = o.p_WR;
  obs.incision_velocity = o.v_WR;
  const control::ArmModel& arm = sim.robot().arm;
  const control::ToolModel tool = sim.scenario().toolModel();
  control::KinematicsData kd;
  control::forwardKinematics(arm, *o.q, kd);
  obs.tip = control::toolTipWorld(kd, tool);
  obs.axis = control::toolAxisWorld(kd, tool);
  control::ArmJacobian J;
  control::pointJacobianWorld(arm, kd, Eigen::Vector3d::Zero(), J);
  obs.J_flange = J;
  obs.servo_lag = o.servo_lag ? Mat(*o.servo_lag) : Mat(Mat::Zero(o.q->size(), o.q->size()));
  control::pointJacobianWorld(arm, kd, tool.p_FT(), J);
  obs.J_tip = J;
  const control::Path& path = sim.path();
  control::PathProjection pr;
  path.projectGlobal(obs.tip, pr);
  obs.path_s = pr.s;
  obs.path_distance = pr.distance;
  obs.path_point = pr.p_WS;
  obs.path_tangent = pr.K_s;
  obs.path_length = path.length();
  obs.truth.q = toVec(sim.plant().q());
  obs.truth.incision = sim.plant().incisionNow();
  obs.truth.trocar_force_n = sim.plant().trocarForce();
  obs.truth.trocar_displacement_m = sim.plant().trocarDisplacement();
  return py::cast(std::move(obs));
}

py::dict controllerInfo(run::Simulation& sim) {
  const control::ArmModel& arm = sim.robot().arm;
  const scenario::Scenario& s = sim.scenario();
  py::dict info;
  std::vector<std::string> names;
  for (int i = 0; i < arm.dof; ++i) names.push_back(arm.joints[static_cast<std::size_t>(i)].name);
  const control::CommandLimits& lim = sim.controller().config().limits;
  info["dof"] = arm.dof;
  info["joint_names"] = names;
  info["q_min"] = toVec(arm.lowerLimits());
  info["q_max"] = toVec(arm.upperLimits());
  info["qd_max"] = toVec(arm.velocityLimits());
  info["qdd_max"] = toVec(lim.acceleration);
  info["qddd_max"] = toVec(lim.jerk);
  info["period"] = s.control.period;
  info["limits"] = std::string(control::toString(s.control.limit_mode));
  const control::Path& path = sim.path();
  Mat points(static_cast<Eigen::Index>(path.size()), 3);
  for (std::size_t i = 0; i < path.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) = path.point(i).transpose();
  }
  info["path_points"] = points;
  info["path_length"] = path.length();
  info["v_tissue"] = s.control.v_tissue;
  info["incision_nominal"] = Eigen::Vector3d(sim.controller().nominalIncisionPoint());
  info["tissue_normal"] = Eigen::Vector3d(s.trocar.normal);
  info["tool_length"] = s.tool.length;
  info["seed"] = s.seed;
  return info;
}

control::JointVector commandFromPython(const py::handle& value, int dof) {
  if (value.is_none()) {
    throw py::value_error("the command is None: expected " + std::to_string(dof) +
                          " joint velocities (rad/s)");
  }
  py::array a;
  try {
    a = py::array::ensure(value);
  } catch (...) {
  }
  if (!a || !(a.dtype().kind() == 'f' || a.dtype().kind() == 'i' || a.dtype().kind() == 'u')) {
    throw py::value_error("the command must be a numeric array of " + std::to_string(dof) +
                          " joint velocities (rad/s), got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))) +
                          (a ? " of dtype " + std::string(py::str(a.dtype())) : std::string()));
  }
  const auto f = py::array_t<double, py::array::forcecast>::ensure(a);
  if (f.ndim() != 1 || f.shape(0) != dof) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < f.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(f.shape(i));
    shape += f.ndim() == 1 ? ",)" : ")";
    throw py::value_error("the command has shape " + shape + ": expected (" + std::to_string(dof) +
                          ",), one velocity per joint (rad/s)");
  }
  control::JointVector qd(dof);
  const auto r = f.unchecked<1>();
  for (int i = 0; i < dof; ++i) {
    qd[i] = r(i);
    if (!std::isfinite(qd[i])) {
      throw py::value_error("the command of joint " + std::to_string(i + 1) + " is " +
                            std::string(py::str(py::float_(qd[i]))) + ": it must be finite (rad/s)");
    }
  }
  return qd;
}

namespace {

/// The Simulation as Python steps it: reset() and step() return the next observation.
class PySimulation {
 public:
  PySimulation(const scenario::Scenario& s, const std::string& model_dir)
      : sim_(s, model_dir) {}

  py::object reset(std::optional<int> seed) {
    sim_.reset(seed);
    return observe();
  }
  py::object step(const py::object& qd) {
    if (sim_.done()) throw py::value_error("the episode is over (done): call reset() first");
    if (qd.is_none()) {
      sim_.step();
    } else {
      const control::JointVector cmd = commandFromPython(qd, sim_.robot().arm.dof);
      if (!observed_) sim_.observation();
      sim_.step(cmd);
    }
    observed_ = false;
    return observe();
  }
  bool done() const { return sim_.done(); }
  double time() const { return sim_.time(); }
  std::string metricsJson() const { return run::metricsToJson(sim_.result()); }
  int exitCode() const { return run::toInt(run::outcomeOf(sim_.result()).code); }
  py::dict info() { return controllerInfo(sim_); }
  py::object last() const { return last_; }
  bool lastLimited() const { return sim_.hasSample() && sim_.sample().belief.control->limited; }
  run::Simulation& sim() { return sim_; }

 private:
  // the next step's observation (the last one again once the episode is over)
  py::object observe() {
    if (!sim_.done()) {
      const run::Observation& o = sim_.observation();
      observed_ = true;
      if (!sim_.done()) last_ = makeObservation(sim_, o);
    }
    return last_;
  }
  run::Simulation sim_;
  bool observed_{false};
  py::object last_ = py::none();
};

/// The shipped controller of a simulation's scenario, as a policy: step(obs) -> qd_cmd from the
/// observation alone (what a Python controller that wraps it computes).
class BuiltinPolicy {
 public:
  explicit BuiltinPolicy(PySimulation& s) {
    const auto* stack = dynamic_cast<const control::ControlStack*>(&s.sim().controller());
    if (stack == nullptr) throw py::value_error("the simulation's controller is not a shipped method");
    stack_ = std::make_unique<control::ControlStack>(stack->arm(), stack->tool(), stack->path(),
                                                     stack->nominalIncisionPoint(), stack->config());
    measured_ = scenario::tracksIncision(s.sim().scenario().control.incision_estimate);
  }
  void reset(const py::object&) { stack_->reset(); }
  Vec step(const Observation& obs) {
    if (measured_) stack_->setIncisionEstimate(obs.incision, obs.incision_velocity);
    // the servos' lag, as the built-in controller reads it (zeros: kinematic, no servos)
    if (!obs.servo_lag.isZero(0.0)) stack_->setServoLag(control::JointMatrix(obs.servo_lag));
    control::JointVector q = obs.q;
    stack_->step(q, out_);
    return toVec(out_.qd_cmd);
  }

 private:
  std::unique_ptr<control::ControlStack> stack_;
  control::ControlStepResult out_;
  bool measured_{false};
};

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<Truth>(m, "Truth", "The world's state a real robot does not measure")
      .def_readonly("q", &Truth::q, "rad, the true joint positions")
      .def_readonly("incision", &Truth::incision, "m, world: where the incision is now")
      .def_readonly("trocar_force_n", &Truth::trocar_force_n, "N, tool on trocar (NaN: kinematic)")
      .def_readonly("trocar_displacement_m", &Truth::trocar_displacement_m,
                    "m, trocar from its anchor (NaN: kinematic)");
  py::class_<Observation>(m, "Observation", "What a controller may measure before step k")
      .def_readonly("k", &Observation::k, "control step index")
      .def_readonly("t", &Observation::t, "s, k * control.period")
      .def_readonly("q", &Observation::q, "rad, the joints as read (sensing noise, filter)")
      .def_readonly("qd", &Observation::qd, "rad/s, the joint velocities")
      .def_readonly("incision", &Observation::incision, "m, world: the incision estimate")
      .def_readonly("incision_velocity", &Observation::incision_velocity,
                    "m/s, world: its velocity (tracker; 0 when nominal)")
      .def_readonly("tip", &Observation::tip, "m, world: the tool tip from q")
      .def_readonly("axis", &Observation::axis, "1, world: the unit tool axis from q")
      .def_readonly("servo_lag", &Observation::servo_lag,
                    "n x n, s: the servos' lag Kv^-1 M from the robot's model (dynamic mode; zeros in "
                    "kinematic): the servos follow qd_d when commanded qd_d + servo_lag qdd_d")
      .def_readonly("J_flange", &Observation::J_flange,
                    "6 x n, world: [v; w] of the flange origin = J_flange qd")
      .def_readonly("J_tip", &Observation::J_tip, "6 x n, world: [v; w] of the tool tip")
      .def_readonly("path_s", &Observation::path_s, "m, arc length of the tip's nearest path point")
      .def_readonly("path_distance", &Observation::path_distance, "m, tip to the path")
      .def_readonly("path_point", &Observation::path_point, "m, world: the nearest path point")
      .def_readonly("path_tangent", &Observation::path_tangent, "1, world: the path's tangent there")
      .def_readonly("path_length", &Observation::path_length, "m")
      .def_readonly("truth", &Observation::truth, "the world's state: not for controllers")
      .def("__repr__", [](const Observation& o) {
        return "<rcmsim.Observation k=" + std::to_string(o.k) + " t=" + std::to_string(o.t) + " s>";
      });

  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init<const scenario::Scenario&, const std::string&>(), py::arg("scenario"),
           py::arg("model_dir"))
      .def("reset", &PySimulation::reset, py::arg("seed") = py::none())
      .def("step", &PySimulation::step, py::arg("qd") = py::none())
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("time", &PySimulation::time)
      .def_property_readonly("observation", &PySimulation::last)
      .def_property_readonly("last_limited", &PySimulation::lastLimited)
      .def("metrics_json", &PySimulation::metricsJson)
      .def("exit_code", &PySimulation::exitCode)
      .def("info", &PySimulation::info);

  py::class_<BuiltinPolicy>(m, "_BuiltinPolicy")
      .def(py::init<PySimulation&>(), py::arg("simulation"))
      .def("reset", &BuiltinPolicy::reset, py::arg("info") = py::none())
      .def("step", &BuiltinPolicy::step, py::arg("obs"));
}

}  // namespace rcmsim::python
