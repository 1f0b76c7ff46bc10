#include "settings.hpp"

#include <charconv>
#include <filesystem>

#include "rcmsim/scenario/path_csv.hpp"
#include "rcmsim/scenario/settings_table.hpp"

namespace rcmsim::scenario {
namespace detail {

std::string yamlNumber(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

// the unit a message gives for a number without one
std::string readUnit(const std::string& unit) { return unit.empty() ? "dimensionless" : unit; }

// the parts every kind of setting has
template <typename C>
Setting<C> base(const char* key, const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s;
  s.key = key;
  s.unit = unit;
  s.doc = doc;
  s.rules = std::move(rules);
  s.component = [](const C&, int) { return std::optional<double>(); };
  return s;
}

// F: a generic accessor, [](auto& c) -> auto& { return c.member; } (RCMSIM_MEMBER below)
template <typename C, typename F>
Setting<C> number(const char* key, F f, const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  const std::string u = readUnit(unit);
  s.read = [f, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readDouble(ctx, n, k, u);
  };
  s.text = [f](const C& c) { return yamlNumber(f(c)); };
  s.number = [f](const C& c) { return std::optional<double>(f(c)); };
  return s;
}

// a number that may be left unset; `used` gives the value used then (written to YAML), or, when
// null, an unset one is not written at all
template <typename C, typename F>
Setting<C> optionalNumber(const char* key, F f, double (*used)(const C&), const char* default_doc,
                          const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.default_doc = default_doc;
  const std::string u = readUnit(unit);
  s.read = [f, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readDouble(ctx, n, k, u);
  };
  s.text = [f, used](const C& c) { return yamlNumber(used ? used(c) : f(c).value_or(0.0)); };
  s.number = [f](const C& c) { return f(c); };
  s.is_set = [f](const C& c) { return f(c).has_value(); };
  s.written_unset = used != nullptr;
  return s;
}

template <typename C, typename F>
Setting<C> integer(const char* key, F f, const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.comment_unit = false;
  s.read = [f](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readInt(ctx, n, k);
  };
  s.text = [f](const C& c) { return std::to_string(f(c)); };
  s.number = [f](const C& c) { return std::optional<double>(static_cast<double>(f(c))); };
  return s;
}

template <typename C, typename F>
Setting<C> boolean(const char* key, F f, const char* doc) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.doc_unit = "bool";
  s.read = [f](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readBool(ctx, n, k);
  };
  s.text = [f](const C& c) { return std::string(f(c) ? "true" : "false"); };
  s.number = [](const C&) { return std::optional<double>(); };
  return s;
}

// a bool that may be left unset (then not written)
template <typename C, typename F>
Setting<C> optionalBoolean(const char* key, F f, const char* doc) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.doc_unit = "bool";
  s.default_doc = "unset";
  s.read = [f](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readBool(ctx, n, k);
  };
  s.text = [f](const C& c) { return std::string(f(c).value_or(false) ? "true" : "false"); };
  s.number = [](const C&) { return std::optional<double>(); };
  s.is_set = [f](const C& c) { return f(c).has_value(); };
  s.written_unset = false;
  return s;
}

template <typename C, typename F>
Setting<C> vector3(const char* key, F f, const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.components = 3;
  const std::string u = unit[0] ? unit : "1";
  s.read = [f, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readVector3(ctx, n, k, u);
  };
  s.text = [f](const C& c) {
    const Eigen::Vector3d& v = f(c);
    return "[" + yamlNumber(v.x()) + ", " + yamlNumber(v.y()) + ", " + yamlNumber(v.z()) + "]";
  };
  s.number = [](const C&) { return std::optional<double>(); };
  s.component = [f](const C& c, int i) { return std::optional<double>(f(c)[i]); };
  return s;
}

template <typename C, typename E, typename F>
Setting<C> choice(const char* key, F f, const char* doc) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.read = [f](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readEnum<E>(ctx, n, k, enumChoices<E>());
  };
  s.text = [f](const C& c) { return std::string(enumName(f(c))); };
  s.number = [](const C&) { return std::optional<double>(); };
  const auto names = enumChoices<E>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    s.choices += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + ("`" + names[i].first + "`");
  }
  return s;
}

// the accessor of a member (or a member's member) of a config struct
#define RCMSIM_MEMBER(expr) [](auto& c) -> auto& { return c.expr; }

const Rule kPositive{Rule::kPositive};
const Rule kNonNegative{Rule::kNonNegative};
const Rule kNegative{Rule::kNegative};
const Rule kEulerStable{Rule::kEulerStable};
Rule atMost(double a) { return {Rule::kAtMost, a}; }
Rule inRange(double a, double b) { return {Rule::kInRange, a, b}; }
Rule openClosed(double a, double b) { return {Rule::kOpenClosed, a, b}; }
Rule intRange(double a, double b) { return {Rule::kIntRange, a, b}; }
const Rule kFinite{Rule::kFinite};
const Rule kEvenPixels{Rule::kEvenPixels};
Rule intAtLeast(double a) { return {Rule::kIntAtLeast, a}; }

// a setting's YAML comment, when it is not the unit
// [x, y]: two numbers
template <typename C, typename F>
Setting<C> vector2(const char* key, F f, const char* unit, const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.components = 2;
  const std::string u = unit[0] ? unit : "1";
  s.read = [f, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    const std::vector<double> v = readNumbers(ctx, n, k, u, 2);
    f(c) = Eigen::Vector2d(v[0], v[1]);
  };
  s.text = [f](const C& c) {
    const Eigen::Vector2d& v = f(c);
    return "[" + yamlNumber(v.x()) + ", " + yamlNumber(v.y()) + "]";
  };
  s.number = [](const C&) { return std::optional<double>(); };
  s.component = [f](const C& c, int i) { return std::optional<double>(f(c)[i]); };
  return s;
}

template <typename C>
Setting<C> withComment(Setting<C> s, const char* comment) {
  s.comment = comment;
  s.comment_unit = comment[0] != '\0';
  return s;
}

// the docs' unit column, when it says more than the unit (the frame of a vector)
template <typename C>
Setting<C> withDocUnit(Setting<C> s, const char* doc_unit) {
  s.doc_unit = doc_unit;
  return s;
}

std::string poseText(const PoseConfig& p) {
  const auto v = [](const Eigen::Vector3d& x) {
    return "[" + yamlNumber(x.x()) + ", " + yamlNumber(x.y()) + ", " + yamlNumber(x.z()) + "]";
  };
  return "{xyz: " + v(p.xyz) + ", rpy: " + v(p.rpy) + "}";
}

// {xyz: m, rpy: rad}; its finiteness is checked with the other poses in Scenario::validate()
template <typename C, typename F>
Setting<C> pose(const char* key, F f, const char* doc) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.comment = "m, rad";
  s.doc_unit = "m, rad";
  s.read = [f](const YamlContext& ctx, const YAML::Node& m, const std::string& k, C& c) {
    PoseConfig& p = f(c);
    readPose(ctx, m, k, p.xyz, p.rpy);
  };
  s.text = [f](const C& c) { return poseText(f(c)); };
  s.number = [](const C&) { return std::optional<double>(); };
  s.check = [f](const Checker& check, const std::string& k, const C& c) {
    check.finiteVector(k + ".xyz", f(c).xyz, "m");
    check.finiteVector(k + ".rpy", f(c).rpy, "rad");
  };
  return s;
}

std::string quotedYaml(const std::string& text) {
  std::string r = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

// a path as the run folder's scenario.yaml writes it: absolute, so that the file runs from there
std::string absolutePath(const std::string& p) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}

// a path in the file, relative to the scenario file's folder
std::string relativeToScenario(const YamlContext& ctx, const std::string& p) {
  const std::filesystem::path f(p);
  return (f.is_absolute() ? f : std::filesystem::path(ctx.source).parent_path() / f)
      .lexically_normal()
      .string();
}

// a string; `quoted`: written in double quotes; `is_set` (optional): left out when empty
template <typename C, typename F>
Setting<C> text(const char* key, F f, const char* doc_unit, const char* default_doc,
                const char* doc, bool quoted) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.doc_unit = doc_unit;
  s.default_doc = default_doc;
  s.read = [f](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readString(ctx, n, k);
  };
  s.text = [f, quoted](const C& c) { return quoted ? quotedYaml(f(c)) : f(c); };
  s.number = [](const C&) { return std::optional<double>(); };
  return s;
}

// a string left out of the YAML while empty
template <typename C, typename F>
Setting<C> optionalText(const char* key, F f, const char* doc_unit, const char* default_doc,
                        const char* doc) {
  Setting<C> s = text<C>(key, f, doc_unit, default_doc, doc, true);
  s.is_set = [f](const C& c) { return !f(c).empty(); };
  s.written_unset = false;
  return s;
}

std::string jointsText(const control::JointVector& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + yamlNumber(q[i]);
  return s + "]";
}

// one value per arm joint: 6 or 7 entries (their match with the arm is checked once the URDF
// is read)
control::JointVector readJoints(const YamlContext& ctx, const YAML::Node& n, const std::string& k,
                                const std::string& unit) {
  const std::vector<double> v = readNumbers(ctx, n, k, unit, -1);
  if (v.size() < static_cast<std::size_t>(control::kMinArmDof) ||
      v.size() > static_cast<std::size_t>(control::kMaxArmDof)) {
    ctx.fail(k, "expected one value per arm joint (6 or 7), got " + std::to_string(v.size()), n);
  }
  control::JointVector q(static_cast<Eigen::Index>(v.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = v[static_cast<std::size_t>(i)];
  return q;
}

// a per-joint list, left out of the YAML while empty (derived from the URDF then)
template <typename C, typename F>
Setting<C> jointList(const char* key, F f, const char* unit, const char* default_doc,
                     const char* doc, std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.default_doc = default_doc;
  s.per_joint = true;
  const std::string u = unit;
  s.read = [f, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    f(c) = readJoints(ctx, n, k, u);
  };
  s.text = [f](const C& c) { return jointsText(f(c)); };
  s.number = [](const C&) { return std::optional<double>(); };
  s.count = [f](const C& c) { return static_cast<int>(f(c).size()); };
  s.component = [f](const C& c, int i) { return std::optional<double>(f(c)[i]); };
  s.is_set = [f](const C& c) { return f(c).size() > 0; };
  s.written_unset = false;
  return s;
}

double normalStiffnessUsed(const TrocarConfig& t) { return t.normalStiffness(); }
double normalDampingUsed(const TrocarConfig& t) { return t.normalDamping(); }

double kTaskUsed(const ControlConfig& c) { return c.augmentedKTask(); }
double jointFilterUsed(const SensingConfig& s) { return s.jointFilterCutoff(); }
double feedforwardFilterUsed(const SensingConfig& s) { return s.trocarFeedforwardFilter(); }

double kRcmUsed(const ControlConfig& c) { return c.augmentedKRcm(); }

}  // namespace

const std::vector<Setting<ControlConfig>>& controlSettings() {
  using C = ControlConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("period", RCMSIM_MEMBER(period), "s", "control period", {kPositive, atMost(1.0)}),
      number<C>("lambda", RCMSIM_MEMBER(lambda), "1/s", "alignment (RCM) gain", {kPositive, kEulerStable}),
      number<C>("approach_gain", RCMSIM_MEMBER(approach_gain), "1/s",
                "tip-to-incision gain in the approach phase", {kPositive, kEulerStable}),
      number<C>("entry_alignment_gain", RCMSIM_MEMBER(entry_alignment_gain), "1/s",
                
                "during the approach, turns the tool about the incision point onto the path's first segment, so that the insertion starts along the path (a rotation about R lies in the alignment task's null space); 0 turns it off (the paper's approach)",
                {kNonNegative, kEulerStable}),
      number<C>("beta", RCMSIM_MEMBER(beta), "1/s", "return-to-path gain", {kNegative, kEulerStable}),
      number<C>("v_tissue", RCMSIM_MEMBER(v_tissue), "m/s", "tip speed along the path (surgical tissue speeds are mm/s to cm/s)", {kPositive, atMost(1.0)}),
      number<C>("approach_tolerance", RCMSIM_MEMBER(approach_tolerance), "m",
                "the approach ends when the tip is this close to the incision point", {kPositive}),
      choice<C, control::NullSpaceMethod>("nullspace", RCMSIM_MEMBER(null_space),
                
                "how the alignment task's null-space projector is built"),
      number<C>("damping", RCMSIM_MEMBER(dls_max_damping), "m",
                
                "largest damping mu of the damped least-squares inverse J^T (J J^T + mu^2 I)^-1, reached at a singular Jacobian; mu is 0 while the smallest singular value of J is above 0.05 and grows smoothly below it (0: plain pseudo-inverse; mixed units of J)",
                {kNonNegative}),
      number<C>("clearance.distance", RCMSIM_MEMBER(clearance_distance), "m",
                "the clearance task (below the RCM and path tasks, in their redundancy) pushes "
                "the arm part nearest the patient or table away while it is nearer than this "
                "(needs `patient`; docs/patient.md)",
                {kPositive}),
      number<C>("clearance.gain", RCMSIM_MEMBER(clearance_gain), "1/s",
                "the clearance task's gain: the part moves away at up to gain * (distance - "
                "clearance); 0 turns the task off (the clearance is still measured)",
                {kNonNegative, kEulerStable}),
      number<C>("joint_limit_gain", RCMSIM_MEMBER(joint_limit_gain), "1/s",
                
                "joint-limit avoidance (secondary task); 0 turns it off", {kNonNegative, kEulerStable}),
      boolean<C>("servo_lead", RCMSIM_MEMBER(servo_lead),
                 "enforce, dynamic: the command leads the servos' lag, S qdd of the plan, S = Kv^-1 M from the robot's model (joint-space inertia and servo gains)"),
      number<C>("path_lever_max", RCMSIM_MEMBER(path_lever_max), "1",
                "enforce, `task_priority` (the other methods weigh the path their own way): the lateral return-to-path correction `beta d` has its full gain only where the lever |ER|/|TR| (flange to incision over tip to incision) is at most this; nearer the pivot its gain falls as |TR|, so that sensor noise on the tip is not amplified into the command. 0: full gain (the paper)",
                {kNonNegative}),
      choice<C, control::LimitMode>("limits", RCMSIM_MEMBER(limit_mode),
                
                "`enforce`: every joint command respects the velocity, acceleration and jerk limits from rest (the path speed is time-scaled, the approach capped, a per-joint safety net last); `report`: the paper's unlimited controller, the limits only measured. See docs/command-limits.md"),
      number<C>("max_tip_speed", RCMSIM_MEMBER(max_tip_speed), "m/s",
                "approach (enforce): the tip's speed cap", {kPositive}),
      number<C>("max_tool_angular_speed", RCMSIM_MEMBER(max_tool_angular_speed), "rad/s",
                "approach (enforce): the tool's angular speed cap", {kPositive}),
      number<C>("corner_tolerance", RCMSIM_MEMBER(corner_tolerance), "m",
                
                "enforce: the largest cut of a path vertex by the tip while its velocity turns there; the tip slows through each vertex as much as the joint limits need for it",
                {kPositive}),
      choice<C, IncisionEstimate>("incision_estimate", RCMSIM_MEMBER(incision_estimate),
                
                "`nominal`: the incision point is `trocar.position` (+ `disturbance.registration_error`), fixed; `measured` (dynamic only): where the abdominal wall holds the incision, from the tracked trocar's centre and the wrist force read each step (the centre less the wall's stretch, force / stiffness; see `sensing`), its velocity fed forward; `tracker`: the trocar's centre alone, where the tool may have pushed it; docs/disturbances.md"),
      choice<C, control::ControlMethod>("method", RCMSIM_MEMBER(method), 
                "the insertion law: `task_priority` (the paper), `augmented_jacobian` (Aghakhani et al. 2013), `weighted` (soft priority); the approach, phases, limits and metrics are shared. docs/controllers.md"),
      optionalNumber<C>("augmented.k_task", RCMSIM_MEMBER(augmented_k_task), &kTaskUsed, "`-beta`", "1/s",
                        
                "`augmented_jacobian` only: the tip's return-to-path gain (the path follower's beta is `-k_task`)",
                        {kPositive, kEulerStable}),
      optionalNumber<C>("augmented.k_rcm", RCMSIM_MEMBER(augmented_k_rcm), &kRcmUsed, "`lambda`", "1/s",
                        
                "`augmented_jacobian` only: the RCM point converges as `exp(-k_rcm t)`",
                        {kPositive, kEulerStable}),
      number<C>("augmented.damping", RCMSIM_MEMBER(augmented.damping), "m",
                
                "`augmented_jacobian` only: damping of the augmented Jacobian below this smallest singular value (about the tip's depth past the incision)",
                {kPositive, atMost(0.1)}),
      number<C>("weighted.w_rcm", RCMSIM_MEMBER(weighted.w_rcm), "", 
                "`weighted` only: weight of the RCM task",
                {kPositive, atMost(1e6)}),
      number<C>("weighted.w_path", RCMSIM_MEMBER(weighted.w_path), "",
                
                "`weighted` only: weight of the tip-velocity task", {kPositive, atMost(1e6)}),
      number<C>("weighted.damping", RCMSIM_MEMBER(weighted.damping), "m",
                
                "`weighted` only: Tikhonov damping of the weighted solve", {kPositive}),
  };
  return s;
}

const std::vector<Setting<SensingConfig>>& sensingSettings() {
  using C = SensingConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("trocar_delay", RCMSIM_MEMBER(trocar_delay), "s",
                
                "a whole number of `control.period`s; age of the trocar reading (`incision_estimate: measured` only)",
                {inRange(0.0, 1.0)}),
      number<C>("trocar_noise_std", RCMSIM_MEMBER(trocar_noise_std), "m",
                
                "white noise per axis on the trocar reading (`measured` only)", {inRange(0.0, 0.01)}),
      number<C>("trocar_filter", RCMSIM_MEMBER(trocar_filter), "s",
                
                "at least 2 control periods; time constant of the alpha-beta tracker that turns the readings into the estimate's position and velocity (`measured` only)",
                {openClosed(0.0, 1.0)}),
      number<C>("joint_noise_std", RCMSIM_MEMBER(joint_noise_std), "rad",
                "white noise on each measured joint angle", {inRange(0.0, 0.1)}),
      // its range depends on control.period: checked with the other cross-key rules
      optionalNumber<C>("joint_filter_cutoff", RCMSIM_MEMBER(joint_filter_cutoff), &jointFilterUsed,
                        "5 with `joint_noise_std` > 0, else 0", "Hz",
                "in [0, 0.5 / `control.period`]; 0: the controller reads the (noisy) joints as they are; else a complementary filter: the estimate is predicted with the applied command and corrected towards the reading with this bandwidth. Unset, it is on at 5 Hz whenever the joints are noisy",
                {}),
      optionalNumber<C>("trocar_feedforward_filter", RCMSIM_MEMBER(trocar_feedforward_filter), &feedforwardFilterUsed,
                        "`trocar_filter`, twice it with trocar or wrist noise", "s",
                "at least 4 control periods; time constant of a second tracker of the same readings whose velocity is fed forward (`measured` only; a slower one passes less of the readings' noise into the command)",
                {openClosed(0.0, 1.0)}),
      integer<C>("command_delay", RCMSIM_MEMBER(command_delay), "control periods",
                 "periods before a command reaches the servos", {intRange(0, 1000)}),
      number<C>("wrist_force_noise_std", RCMSIM_MEMBER(wrist_force_noise_std), "N",
                "white noise per axis on the wrist force/torque sensor's force (payload-compensated: the trocar's contact force on the tool; `measured` only)",
                {inRange(0.0, 1.0)}),
      number<C>("wrist_force_filter", RCMSIM_MEMBER(wrist_force_filter), "s",
                "time constant of the first-order low-pass of the wrist force (0: none): the ring's contact comes as impulses, which the wall's stretch averages (`measured` only)",
                {inRange(0.0, 1.0)}),
      number<C>("wall_stiffness_scale", RCMSIM_MEMBER(wall_stiffness_scale), "1",
                "the abdominal wall's stiffness the estimate assumes, as a multiple of the trocar mount's true `stiffness` and `normal_stiffness` (1: identified exactly; `measured` only)",
                {inRange(0.1, 10.0)}),
      optionalNumber<C>("ventilator_rate", RCMSIM_MEMBER(ventilator_rate), nullptr,
                        "`disturbance.trocar_motion.frequency`", "Hz",
                "the breathing rate the incision estimate's breath model assumes: a ventilated patient breathes at the rate the ventilator is set to, which the robot reads from it (0: no breath model). Used with `measured` when a reading is noisy (`trocar_noise_std` or `wrist_force_noise_std` > 0); below a quarter of the control rate",
                {inRange(0.0, 5.0)}),
      number<C>("breathing_filter", RCMSIM_MEMBER(breathing_filter), "s",
                "at least 4 control periods; time constant of the estimate with the breath model (`measured` with a noisy reading): it follows breathing at `ventilator_rate` and a drift at constant velocity without lag, and averages the readings' noise over about this long",
                {openClosed(0.0, 5.0)}),
  };
  return s;
}

const std::vector<Setting<KinematicConfig>>& kinematicSettings() {
  using C = KinematicConfig;
  static const std::vector<Setting<C>> s = {
      choice<C, KinematicIntegration>(
          "integration", RCMSIM_MEMBER(integration),
          "`pose`: the flange pose is integrated from the commanded twist; `joint`: the joint "
          "angles are integrated from the joint command"),
  };
  return s;
}

const std::vector<Setting<PhysicsConfig>>& physicsSettings() {
  using C = PhysicsConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("timestep", RCMSIM_MEMBER(timestep), "s",
                "MuJoCo step; in dynamic mode `control.period` must be a whole number (>= 1) of "
                "steps",
                {kPositive, atMost(0.01)}),
      choice<C, PhysicsIntegrator>(
          "integrator", RCMSIM_MEMBER(integrator),
          "`implicitfast`: implicit in joint damping and the servos' kv, explicit in the rest "
          "(rcmsim's step); `implicit`: MuJoCo's own implicit integrator"),
      number<C>("servo_bandwidth", RCMSIM_MEMBER(servo_bandwidth), "rad/s",
                "every joint's velocity servo gets kv_i = bandwidth x M_ii(initial_q); at most "
                "10 / `timestep`",
                {kPositive}),
      integer<C>("contact_substeps", RCMSIM_MEMBER(contact_substeps), "",
                 "each physics step that starts with the tool shaft touching the trocar ring, or "
                 "within 20 µm of it, is split into this many: at 1 ms a shaft wedged in the ring "
                 "is not resolved, and its force and play come out too large (2: the peak force at "
                 "most 3 times the converged one, 8: converged; docs/world-model.md); 1: no split. "
                 "Steps away from the ring do not change",
                 {intRange(1, 64)}),
  };
  return s;
}

const std::vector<Setting<ToolConfig>>& toolSettings() {
  using C = ToolConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("length", RCMSIM_MEMBER(length), "m", "mount origin to tip, along the mount "
                "frame's +z", {kPositive, atMost(2.0)}),
      number<C>("radius", RCMSIM_MEMBER(radius), "m", "< `length`; shaft radius",
                {kPositive, atMost(0.02)}),
      pose<C>("mount", RCMSIM_MEMBER(mount),
              "`{xyz, rpy}`: the tool frame in the tip link's frame (for the Panda: the `flange` "
              "link); the shaft runs along its +z"),
  };
  return s;
}

const std::vector<Setting<TrocarConfig>>& trocarSettings() {
  using C = TrocarConfig;
  Setting<C> normal = vector3<C>("normal", RCMSIM_MEMBER(normal), "1",
                                 "non-zero; outward tissue normal (towards the robot); "
                                 "normalised on load",
                                 {kFinite});
  normal.comment_unit = false;
  normal.doc_unit = "1, world";
  normal.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& t) {
    t.normal = readVector3(ctx, n, k, "1");
    if (!(t.normal.norm() > 1e-9)) {
      ctx.fail(k, "[0, 0, 0] must be a non-zero vector (it is normalised on load)", n);
    }
    t.normal.normalize();
  };
  static const std::vector<Setting<C>> s = {
      withDocUnit(withComment(vector3<C>("position", RCMSIM_MEMBER(position), "m",
                                         "the nominal incision point; within the reach bound "
                                         "(below)",
                                         {kFinite}),
                              "m, world"),
                  "m, world"),
      normal,
      number<C>("stiffness", RCMSIM_MEMBER(stiffness), "N/m", "lateral mount stiffness",
                {kPositive}),
      number<C>("damping", RCMSIM_MEMBER(damping), "N s/m", "lateral mount damping",
                {kNonNegative}),
      number<C>("clearance", RCMSIM_MEMBER(clearance), "m",
                "radial gap between the trocar ring and the shaft", {kNonNegative, atMost(0.01)}),
      optionalNumber<C>("normal_stiffness", RCMSIM_MEMBER(normal_stiffness), &normalStiffnessUsed,
                        "= `stiffness`", "N/m", "mount stiffness along the normal", {kPositive}),
      optionalNumber<C>("normal_damping", RCMSIM_MEMBER(normal_damping), &normalDampingUsed,
                        "= `damping`", "N s/m", "mount damping along the normal", {kNonNegative}),
  };
  return s;
}

const std::vector<Setting<WatchdogConfig>>& watchdogSettings() {
  using C = WatchdogConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("rcm_error_limit", RCMSIM_MEMBER(rcm_error_limit), "m",
                "the run aborts when the RCM error exceeds this during the insertion", {kPositive}),
      number<C>("trocar_force_limit", RCMSIM_MEMBER(trocar_force_limit), "N",
                "the run aborts when the trocar force exceeds this (dynamic)", {kPositive}),
      number<C>("approach_stall_time", RCMSIM_MEMBER(approach_stall_time), "s",
                "the run aborts when the approach brings the tip no nearer the incision point (by 1 % of the nearest it has come) within this long: the tip is blocked (on the trocar's ring, beside a port the registration misplaced). 0: off",
                {inRange(0.0, 1e6)}),
  };
  return s;
}

const std::vector<Setting<OutputConfig>>& outputSettings() {
  using C = OutputConfig;
  Setting<C> width = integer<C>("width", RCMSIM_MEMBER(width), "px", "video and frame width",
                                {kEvenPixels});
  width.comment = "px";
  Setting<C> height = integer<C>("height", RCMSIM_MEMBER(height), "px", "video and frame height",
                                 {kEvenPixels});
  height.comment = "px";
  static const std::vector<Setting<C>> s = {
      boolean<C>("video", RCMSIM_MEMBER(video), "write an MP4 video (ffmpeg)"),
      boolean<C>("plots", RCMSIM_MEMBER(plots), "write the figures (gnuplot)"),
      width,
      height,
      integer<C>("fps", RCMSIM_MEMBER(fps), "frames per second",
                 "frames per simulated second", {intRange(1, 240)}),
      choice<C, CameraView>("camera", RCMSIM_MEMBER(camera), "the video's camera"),
      withDocUnit(vector3<C>("free_camera.lookat", RCMSIM_MEMBER(free_camera.lookat), "m",
                             "the point the free camera looks at", {kFinite}),
                  "m, world"),
      number<C>("free_camera.distance", RCMSIM_MEMBER(free_camera.distance), "m",
                "the free camera's distance from `lookat`", {kPositive}),
      number<C>("free_camera.azimuth", RCMSIM_MEMBER(free_camera.azimuth), "deg",
                "the free camera's azimuth about world z", {kFinite}),
      number<C>("free_camera.elevation", RCMSIM_MEMBER(free_camera.elevation), "deg",
                "the free camera's elevation", {inRange(-90.0, 90.0)}),
      boolean<C>("side_by_side", RCMSIM_MEMBER(side_by_side),
                 "overview and incision views side by side"),
      integer<C>("log_every", RCMSIM_MEMBER(log_every), "control steps",
                 "control steps per CSV row", {intAtLeast(1)}),
  };
  return s;
}

const std::vector<Setting<DisturbanceConfig>>& disturbanceSettings() {
  using C = DisturbanceConfig;
  static const std::vector<Setting<C>> s = {
      withDocUnit(vector3<C>("trocar_motion.amplitude", RCMSIM_MEMBER(trocar_motion.amplitude),
                             "m",
                             "each component; the mount's anchor moves as amplitude sin(2 pi "
                             "frequency t + phase), z along the outward normal",
                             {inRange(-0.05, 0.05)}),
                  "m, trocar frame"),
      number<C>("trocar_motion.frequency", RCMSIM_MEMBER(trocar_motion.frequency), "Hz",
                "breathing frequency (0.25 Hz: 15 breaths per minute)", {openClosed(0.0, 5.0)}),
      number<C>("trocar_motion.phase", RCMSIM_MEMBER(trocar_motion.phase), "rad",
                "phase of the motion at t = 0", {kFinite}),
      withDocUnit(vector3<C>("registration_error", RCMSIM_MEMBER(registration_error), "m",
                             "each component; the controller's incision point minus the true "
                             "one (nominal and measured)",
                             {inRange(-0.05, 0.05)}),
                  "m, trocar frame"),
  };
  return s;
}

const std::vector<Setting<ExpectConfig>>& expectSettings() {
  using C = ExpectConfig;
  const auto threshold = [](const char* key, auto f, const char* unit, const char* doc,
                            std::vector<Rule> rules) {
    return optionalNumber<C>(key, f, nullptr, "unset", unit, doc, std::move(rules));
  };
  Setting<C> progress = threshold("path_progress_min", RCMSIM_MEMBER(path_progress_min), "",
                                  "the least fraction of the path's length reached",
                                  {inRange(0.0, 1.0)});
  Setting<C> ratio = threshold("rcm_drift_ratio_max", RCMSIM_MEMBER(rcm_drift_ratio_max), "",
                               "the largest RMS of the RCM error's last tenth over its first",
                               {kNonNegative});
  static const std::vector<Setting<C>> s = {
      threshold("rcm_error_max", RCMSIM_MEMBER(rcm_error_max), "m", "the largest RCM error",
                {kNonNegative}),
      threshold("rcm_error_rms", RCMSIM_MEMBER(rcm_error_rms), "m", "the largest RCM error RMS",
                {kNonNegative}),
      threshold("path_error_rms", RCMSIM_MEMBER(path_error_rms), "m",
                "the largest path error RMS", {kNonNegative}),
      threshold("path_error_std", RCMSIM_MEMBER(path_error_std), "m",
                "the largest path error standard deviation", {kNonNegative}),
      threshold("path_error_max", RCMSIM_MEMBER(path_error_max), "m", "the largest path error",
                {kNonNegative}),
      threshold("trocar_force_max", RCMSIM_MEMBER(trocar_force_max), "N",
                "the largest trocar force (dynamic)", {kNonNegative}),
      threshold("rcm_error_trocar_max", RCMSIM_MEMBER(rcm_error_trocar_max), "m",
                "the largest distance of the trocar's own centre to the axis (dynamic)",
                {kNonNegative}),
      progress,
      optionalBoolean<C>("admissible", RCMSIM_MEMBER(admissible),
                         "every command within the velocity, acceleration and jerk limits"),
      threshold("rcm_drift_slope_max", RCMSIM_MEMBER(rcm_drift_slope_max), "m/s",
                "the largest least-squares slope of the RCM error over the insertion",
                {kFinite}),
      ratio,
      threshold("clearance_min", RCMSIM_MEMBER(clearance_min), "m",
                "the smallest clearance of the arm to the patient and table must be at least "
                "this (needs `patient`)",
                {kFinite}),
  };
  return s;
}

const std::vector<Setting<PatientConfig>>& patientSettings() {
  using C = PatientConfig;
  static const std::vector<Setting<C>> s = {
      boolean<C>("enabled", RCMSIM_MEMBER(enabled),
                 "an operating table and the patient's abdomen on it; the trocar sits on the "
                 "abdomen at `port` (docs/patient.md)"),
      [] {
        Setting<C> p = pose<C>("pose", RCMSIM_MEMBER(pose),
                               "`{xyz, rpy}`: the patient frame P (the centre of the abdomen's "
                               "base on the table top; z up, x across the table, y along it) in "
                               "the arm's base frame");
        return p;
      }(),
      withDocUnit(vector3<C>("table.size", RCMSIM_MEMBER(table_size), "m",
                             "the table box's extents along P's x, y and, from its top down, z",
                             {kPositive}),
                  "m, patient frame"),
      withDocUnit(vector2<C>("table.offset", RCMSIM_MEMBER(table_offset), "m",
                             "the table top's centre (x, y) from P's origin", {kFinite}),
                  "m, patient frame"),
      withDocUnit(vector3<C>("abdomen.size", RCMSIM_MEMBER(abdomen_size), "m",
                             "the abdomen's semi-axes along P's x, y, z: the half ellipsoid above "
                             "the table top",
                             {kPositive}),
                  "m, patient frame"),
      withDocUnit(vector2<C>("port", RCMSIM_MEMBER(port), "m",
                             "the port's (x, y) in P, inside the abdomen's footprint: "
                             "trocar.position is the abdomen's surface above it",
                             {kFinite}),
                  "m, patient frame"),
      number<C>("port_exclusion", RCMSIM_MEMBER(port_exclusion), "m",
                "the tool's clearance leaves out its shaft this close above the incision "
                "point: the part of it in the trocar's cannula and housing, which stand out of the skin",
                {kNonNegative, atMost(0.2)}),
  };
  return s;
}

bool isFileNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

const std::vector<Setting<Scenario>>& topLevelSettings() {
  using C = Scenario;
  Setting<C> name = text<C>("name", RCMSIM_MEMBER(name), "string", "", 
                            "a file-name token `[A-Za-z0-9_.-]+` (not `.` or `..`), used in "
                            "output names",
                            false);
  name.check = [](const Checker& check, const std::string& k, const C& c) {
    bool safe = !c.name.empty() && c.name != "." && c.name != "..";
    for (char ch : c.name) safe = safe && isFileNameChar(ch);
    if (!safe) check.fail(k, "'" + c.name + "' must be a file-name token [A-Za-z0-9_.-]+");
  };
  Setting<C> seed = integer<C>("seed", RCMSIM_MEMBER(seed), "",
                 "every random draw of the run (the sensing noise) comes from it, one stream per "
                 "sensor, so reruns are bit-identical and another seed gives other draws",
                 {intAtLeast(0)});
  seed.doc_unit = "integer";
  static const std::vector<Setting<C>> s = {
      name,
      choice<C, Mode>("mode", RCMSIM_MEMBER(mode),
                      "`kinematic`: no dynamics, the arm follows the command exactly; "
                      "`dynamic`: MuJoCo, velocity servos and a compliant trocar"),
      number<C>("duration", RCMSIM_MEMBER(duration), "s",
                "an upper bound; the run ends earlier at the path's end", {kPositive}),
      seed,
  };
  return s;
}

const std::vector<Setting<RobotConfig>>& robotSettings() {
  using C = RobotConfig;
  Setting<C> urdf = optionalText<C>(
      "urdf", RCMSIM_MEMBER(urdf), "path", "the shipped Panda (`models/arm.urdf`)",
      "the arm's URDF, relative to the scenario file (docs/robots.md): 6 or 7 "
      "revolute/continuous joints from `base_link` to `tip_link`");
  urdf.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& r) {
    r.urdf = readString(ctx, n, k);
    if (r.urdf.empty()) ctx.fail(k, "expected a path to a URDF file, got ''", n);
    r.urdf_resolved = relativeToScenario(ctx, r.urdf);
  };
  urdf.text = [](const C& r) { return quotedYaml(absolutePath(r.urdf_resolved)); };

  Setting<C> package_path = base<C>(
      "package_path", "",
      "folders searched for `package://NAME/...` meshes (relative to the scenario file), before "
      "`ROS_PACKAGE_PATH` and the URDF's own folder",
      {});
  package_path.doc_unit = "list of folders";
  package_path.default_doc = "none";
  package_path.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& r) {
    const YAML::Node list = n.IsScalar() ? YAML::Node(std::vector<std::string>{n.Scalar()}) : n;
    if (!list.IsSequence()) ctx.fail(k, "expected a list of folders", n);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string d = readString(ctx, list[i], indexKey(k, i));
      const std::string resolved = relativeToScenario(ctx, d);
      // a folder that is not there is a typo, not a place to look
      std::error_code ec;
      if (!std::filesystem::is_directory(resolved, ec)) {
        ctx.fail(indexKey(k, i), "'" + d + "' (" + resolved + ") is not a folder", list[i]);
      }
      r.package_path.push_back(d);
      r.package_path_resolved.push_back(resolved);
    }
  };
  package_path.text = [](const C& r) {
    std::string t = "[";
    for (std::size_t i = 0; i < r.package_path_resolved.size(); ++i) {
      t += (i ? ", " : "") + quotedYaml(absolutePath(r.package_path_resolved[i]));
    }
    return t + "]";
  };
  package_path.number = [](const C&) { return std::optional<double>(); };
  package_path.is_set = [](const C& r) { return !r.package_path_resolved.empty(); };
  package_path.written_unset = false;

  Setting<C> initial_q = jointList<C>(
      "initial_q", RCMSIM_MEMBER(initial_q), "rad",
      "Panda: `[0, -0.3, 0, -2.2, 0, 2.0, 0.8]`; with `urdf` set: `auto`",
      "one value per joint, each within its joint's limits; the initial tool tip must be outside "
      "the body. `auto`: found with the tool along the normal, the tip 30-60 mm above the "
      "incision, joints away from their limits (docs/robots.md); exit 2 with the reason when none "
      "is found",
      {kFinite});
  initial_q.doc_unit = "rad, or `auto`";
  initial_q.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& r) {
    if (n.IsScalar() && n.Scalar() == "auto") {
      r.initial_q_auto = true;
      r.initial_q.resize(0);
      return;
    }
    if (!n.IsSequence()) ctx.fail(k, "expected a list of joint angles (rad) or auto", n);
    r.initial_q = readJoints(ctx, n, k, "rad");
    r.initial_q_auto = false;
  };
  initial_q.text = [](const C& r) {
    return r.initial_q_auto ? std::string("auto") : jointsText(r.initial_q);
  };
  initial_q.count = [](const C& r) {
    return r.initial_q_auto ? 0 : static_cast<int>(r.initial_q.size());
  };
  initial_q.is_set = nullptr;
  initial_q.written_unset = true;

  Setting<C> friction = jointList<C>(
      "joint_friction", RCMSIM_MEMBER(joint_friction), "N m", "",
      "one number (every joint) or one per joint; Coulomb friction added to the URDF's "
      "`<dynamics friction>` (MuJoCo `frictionloss`); dynamic only",
      {inRange(0.0, 50.0)});
  friction.per_joint = false;
  friction.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& r) {
    if (n.IsScalar()) {
      r.joint_friction_all = readDouble(ctx, n, k, "N m");
      r.joint_friction.resize(0);
    } else {
      r.joint_friction = readJoints(ctx, n, k, "N m");
    }
  };
  friction.text = [](const C& r) {
    return r.joint_friction.size() > 0 ? jointsText(r.joint_friction)
                                       : yamlNumber(r.joint_friction_all);
  };
  friction.number = [](const C& r) { return std::optional<double>(r.joint_friction_all); };
  friction.is_set = nullptr;
  friction.written_unset = true;

  static const std::vector<Setting<C>> s = {
      urdf,
      optionalText<C>("base_link", RCMSIM_MEMBER(base_link), "link name", "the URDF's root link",
                      "where the chain starts; welded to the world at `base_pose`"),
      optionalText<C>("tip_link", RCMSIM_MEMBER(tip_link), "link name",
                      "the end of the single chain of moving joints",
                      "where the chain ends; required when the tree branches (grippers, "
                      "sensors)"),
      package_path,
      [] {
        Setting<C> p = pose<C>("base_pose", RCMSIM_MEMBER(base_pose),
                               "`{xyz, rpy}`: the base link's pose in the world (rpy: R = Rz Ry "
                               "Rx)");
        p.default_doc = "identity";
        return p;
      }(),
      initial_q,
      jointList<C>("limits.acceleration", RCMSIM_MEMBER(acceleration_limits), "rad/s^2",
                   "Panda: `[15, 7.5, 10, 12.5, 15, 20, 20]` (Franka's published figures); with "
                   "`urdf` set: each joint's URDF velocity limit / 0.2 s",
                   "one value per joint; the joint acceleration limits of the command",
                   {kPositive}),
      jointList<C>("limits.jerk", RCMSIM_MEMBER(jerk_limits), "rad/s^3",
                   "Panda: `[7500, 3750, 5000, 6250, 7500, 10000, 10000]` (Franka's); with "
                   "`urdf` set: acceleration / 0.01 s",
                   "one value per joint; the joint jerk limits", {kPositive}),
      friction,
  };
  return s;
}

std::string pathShape(const PathConfig& p) {
  return std::string("path.type '") + enumName(p.type) + "'";
}

const std::vector<Setting<PathConfig>>& pathSettings() {
  using C = PathConfig;
  const auto generated = [](const C& p) {
    return p.type == PathType::kHelix || p.type == PathType::kCircle;
  };
  const auto only = [](Setting<C> s, std::function<bool(const C&)> applies) {
    s.applies = std::move(applies);
    return s;
  };
  Setting<C> points = base<C>("points", "m",
                              "polyline only: a sequence of `[x, y, z]` points in `frame`", {});
  points.default_doc = "(required for polyline)";
  points.required = "path.type polyline";
  points.block = true;
  points.applies = [](const C& p) { return p.type == PathType::kPolyline; };
  points.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& p) {
    if (!n.IsSequence()) {
      ctx.fail(k, "expected a sequence of [x, y, z] points (m), got " + describe(n), n);
    }
    p.points.clear();
    for (std::size_t i = 0; i < n.size(); ++i) p.points.push_back(readVector3(ctx, n[i], indexKey(k, i), "m"));
  };
  points.text = [](const C& p) {
    std::string t;
    for (const Eigen::Vector3d& x : p.points) {
      t += "    - [" + yamlNumber(x.x()) + ", " + yamlNumber(x.y()) + ", " + yamlNumber(x.z()) + "]\n";
    }
    return t;
  };
  points.number = [](const C&) { return std::optional<double>(); };

  Setting<C> file = base<C>("file", "",
                            "csv only: the CSV file, relative to the scenario file's folder", {});
  file.doc_unit = "path";
  file.default_doc = "(required for csv)";
  file.required = "path.type csv";
  file.applies = [](const C& p) { return p.type == PathType::kCsv; };
  file.read = [](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& p) {
    p.file = readString(ctx, n, k);
    const std::filesystem::path f(p.file);
    p.file_resolved =
        f.is_absolute() ? p.file : (std::filesystem::path(ctx.source).parent_path() / f).string();
    p.points = readPathCsv(p.file_resolved, ctx.source);
  };
  file.text = [](const C& p) {
    const std::string f = p.file_resolved.empty() ? p.file : p.file_resolved;
    std::error_code ec;
    const std::string abs = std::filesystem::absolute(f, ec).string();
    return quotedYaml(ec ? f : abs);
  };
  file.number = [](const C&) { return std::optional<double>(); };

  static const std::vector<Setting<C>> s = {
      choice<C, PathFrame>("frame", RCMSIM_MEMBER(frame),
                           "the frame of `points` and of the CSV rows (helix and circle are "
                           "always in the trocar frame)"),
      choice<C, PathType>("type", RCMSIM_MEMBER(type),
                          "how the path is given: points, a generated helix or circle, or a CSV "
                          "file; a key of another type is an error"),
      number<C>("corner_radius", RCMSIM_MEMBER(corner_radius), "m",
                "every corner of the polyline (given, generated or read) is replaced by a "
                "circular arc of this radius tangent to both segments, sampled every 5 degrees; "
                "the tangent length is capped at half of each adjacent segment. 0 keeps sharp "
                "corners. The rounded polyline is the reference for the controller and for the "
                "path error. With `control.limits: enforce` a sharp corner is followed as given, "
                "the tip slowing through it (docs/command-limits.md); with `report` a sharp "
                "corner is a step of the tool's angular velocity at the pivot, which the arm's "
                "velocity servos follow with a transient RCM error (docs/dynamic-gains.md)",
                {kNonNegative}),
      points,
      file,
      only(number<C>("entry_depth", RCMSIM_MEMBER(helix.entry_depth), "m",
                     "helix and circle: straight entry along -z before the turns", {kPositive}),
           generated),
      only(number<C>("radius", RCMSIM_MEMBER(helix.radius), "m", "helix and circle: the radius",
                     {kPositive}),
           generated),
      only(number<C>("pitch", RCMSIM_MEMBER(helix.pitch), "m per turn",
                     "helix only: descent per turn", {kPositive}),
           [](const C& p) { return p.type == PathType::kHelix; }),
      only(withComment(number<C>("turns", RCMSIM_MEMBER(helix.turns), "turns",
                                 "helix and circle: the number of turns, may be fractional",
                                 {kPositive}),
                       ""),
           generated),
      only(integer<C>("points_per_turn", RCMSIM_MEMBER(helix.points_per_turn), "",
                      "helix and circle: polyline points per turn (at most 1e6 points in all)",
                      {intAtLeast(3)}),
           generated),
  };
  return s;
}

std::string describeRules(const std::string& name, const std::vector<Rule>& rules) {
  std::string out;
  for (const Rule& r : rules) {
    std::string t;
    switch (r.kind) {
      case Rule::kPositive: t = "> 0"; break;
      case Rule::kNonNegative: t = ">= 0"; break;
      case Rule::kNegative: t = "< 0"; break;
      case Rule::kAtMost: t = "<= " + formatNumber(r.a); break;
      case Rule::kInRange: t = "[" + formatNumber(r.a) + ", " + formatNumber(r.b) + "]"; break;
      case Rule::kOpenClosed: t = "(" + formatNumber(r.a) + ", " + formatNumber(r.b) + "]"; break;
      case Rule::kEulerStable: t = "`abs(" + name + ")*period <= 2`"; break;
      case Rule::kIntRange:
        t = "integer " + formatNumber(r.a) + ".." + formatNumber(r.b);
        break;
      case Rule::kFinite: t = "finite"; break;
      case Rule::kEvenPixels: t = "even, 16..4096"; break;
      case Rule::kIntAtLeast: t = "integer >= " + formatNumber(r.a); break;
    }
    out += (out.empty() ? "" : " and ") + t;
  }
  return out;
}

}  // namespace detail

namespace {

template <typename C>
void appendInfo(std::vector<SettingInfo>& out, const std::string& section,
                const std::vector<detail::Setting<C>>& settings) {
  const C defaults{};
  for (const auto& s : settings) {
    SettingInfo i;
    i.section = section.empty() ? "top-level" : section;
    i.key = detail::fullKey(section, s.key);
    i.default_is_value = s.default_doc.empty();
    i.per_joint = s.per_joint;
    i.components = s.components;
    const bool is_enum = !s.choices.empty();
    i.unit = is_enum ? "enum" : !s.doc_unit.empty() ? s.doc_unit : (s.unit.empty() ? "1" : s.unit);
    i.default_text = !s.default_doc.empty() ? s.default_doc
                     : is_enum             ? "`" + s.text(defaults) + "`"
                                           : s.text(defaults);
    const std::string name = s.key.substr(s.key.rfind('.') + 1);
    i.range = is_enum ? s.choices : detail::describeRules(name, s.rules);
    i.doc = s.doc;
    out.push_back(i);
  }
}

}  // namespace

std::vector<SettingInfo> settingsTable() {
  std::vector<SettingInfo> out;
  appendInfo(out, "", detail::topLevelSettings());
  appendInfo(out, "kinematic", detail::kinematicSettings());
  appendInfo(out, "control", detail::controlSettings());
  appendInfo(out, "physics", detail::physicsSettings());
  appendInfo(out, "robot", detail::robotSettings());
  appendInfo(out, "tool", detail::toolSettings());
  appendInfo(out, "trocar", detail::trocarSettings());
  appendInfo(out, "path", detail::pathSettings());
  appendInfo(out, "watchdog", detail::watchdogSettings());
  appendInfo(out, "output", detail::outputSettings());
  appendInfo(out, "sensing", detail::sensingSettings());
  appendInfo(out, "disturbance", detail::disturbanceSettings());
  appendInfo(out, "patient", detail::patientSettings());
  appendInfo(out, "expect", detail::expectSettings());
  return out;
}

std::vector<std::string> settingsSections() {
  std::vector<std::string> out;
  for (const SettingInfo& i : settingsTable()) {
    if (out.empty() || out.back() != i.section) out.push_back(i.section);
  }
  return out;
}

std::string settingsMarkdown(const std::string& section) {
  std::string md =
      "| key | unit | default | range / meaning |\n|-----|------|---------|-----------------|\n";
  for (const SettingInfo& i : settingsTable()) {
    if (i.section != section) continue;
    const std::string key =
        i.key.rfind(section + ".", 0) == 0 ? i.key.substr(section.size() + 1) : i.key;
    md += "| `" + key + "` | " + i.unit + " | " + i.default_text + " | " +
          (i.range.empty() ? "" : i.range + "; ") + i.doc + " |\n";
  }
  return md;
}

}  // namespace rcmsim::scenario
