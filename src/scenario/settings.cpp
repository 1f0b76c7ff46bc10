#include "settings.hpp"

#include <charconv>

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
  return s;
}

double normalStiffnessUsed(const TrocarConfig& t) { return t.normalStiffness(); }
double normalDampingUsed(const TrocarConfig& t) { return t.normalDamping(); }

double kTaskUsed(const ControlConfig& c) { return c.augmentedKTask(); }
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
      number<C>("v_tissue", RCMSIM_MEMBER(v_tissue), "m/s", "tip speed along the path", {kPositive}),
      number<C>("approach_tolerance", RCMSIM_MEMBER(approach_tolerance), "m",
                "the approach ends when the tip is this close to the incision point", {kPositive}),
      choice<C, decltype(C::nullspace)>("nullspace", RCMSIM_MEMBER(nullspace),
                
                "how the alignment task's null-space projector is built"),
      number<C>("damping", RCMSIM_MEMBER(damping), "m",
                
                "largest damping mu of the damped least-squares inverse J^T (J J^T + mu^2 I)^-1, reached at a singular Jacobian; mu is 0 while the smallest singular value of J is above 0.05 and grows smoothly below it (0: plain pseudo-inverse; mixed units of J)",
                {kNonNegative}),
      number<C>("joint_limit_gain", RCMSIM_MEMBER(joint_limit_gain), "1/s",
                
                "joint-limit avoidance (secondary task); 0 turns it off", {kNonNegative, kEulerStable}),
      choice<C, decltype(C::limits)>("limits", RCMSIM_MEMBER(limits),
                
                "`enforce`: every joint command respects the velocity, acceleration and jerk limits from rest (the path speed is time-scaled, the approach capped, a per-joint safety net last); `report`: the paper's unlimited controller, the limits only measured. See docs/command-limits.md"),
      number<C>("max_tip_speed", RCMSIM_MEMBER(max_tip_speed), "m/s",
                "approach (enforce): the tip's speed cap", {kPositive}),
      number<C>("max_tool_angular_speed", RCMSIM_MEMBER(max_tool_angular_speed), "rad/s",
                "approach (enforce): the tool's angular speed cap", {kPositive}),
      number<C>("corner_tolerance", RCMSIM_MEMBER(corner_tolerance), "m",
                
                "enforce: the largest cut of a path vertex by the tip while its velocity turns there; the tip slows through each vertex as much as the joint limits need for it",
                {kPositive}),
      choice<C, decltype(C::incision_estimate)>("incision_estimate", RCMSIM_MEMBER(incision_estimate),
                
                "`nominal`: the incision point is `trocar.position` (+ `disturbance.registration_error`), fixed; `measured` (dynamic only): the trocar's centre read each step (see `sensing`), its velocity fed forward; docs/disturbances.md"),
      choice<C, decltype(C::method)>("method", RCMSIM_MEMBER(method), 
                "the insertion law: `task_priority` (the paper), `augmented_jacobian` (Aghakhani et al. 2013), `weighted` (soft priority); the approach, phases, limits and metrics are shared. docs/controllers.md"),
      optionalNumber<C>("augmented.k_task", RCMSIM_MEMBER(augmented_k_task), &kTaskUsed, "`-beta`", "1/s",
                        
                "`augmented_jacobian` only: the tip's return-to-path gain (the path follower's beta is `-k_task`)",
                        {kPositive, kEulerStable}),
      optionalNumber<C>("augmented.k_rcm", RCMSIM_MEMBER(augmented_k_rcm), &kRcmUsed, "`lambda`", "1/s",
                        
                "`augmented_jacobian` only: the RCM point converges as `exp(-k_rcm t)`",
                        {kPositive, kEulerStable}),
      number<C>("augmented.damping", RCMSIM_MEMBER(augmented_damping), "m",
                
                "`augmented_jacobian` only: damping of the augmented Jacobian below this smallest singular value (about the tip's depth past the incision)",
                {kPositive, atMost(0.1)}),
      number<C>("weighted.w_rcm", RCMSIM_MEMBER(weighted_w_rcm), "", 
                "`weighted` only: weight of the RCM task",
                {kPositive, atMost(1e6)}),
      number<C>("weighted.w_path", RCMSIM_MEMBER(weighted_w_path), "",
                
                "`weighted` only: weight of the tip-velocity task", {kPositive, atMost(1e6)}),
      number<C>("weighted.damping", RCMSIM_MEMBER(weighted_damping), "m",
                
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
      number<C>("joint_filter_cutoff", RCMSIM_MEMBER(joint_filter_cutoff), "Hz",
                
                "in [0, 0.5 / `control.period`]; 0: the controller reads the (noisy) joints as they are; else a complementary filter: the estimate is predicted with the applied command and corrected towards the reading with this bandwidth",
                {}),
      integer<C>("command_delay", RCMSIM_MEMBER(command_delay), "control periods",
                 "periods before a command reaches the servos", {intRange(0, 1000)}),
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
  };
  return s;
}

const std::vector<Setting<ToolConfig>>& toolSettings() {
  using C = ToolConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("length", RCMSIM_MEMBER(length), "m", "mount origin to tip, along the mount "
                "frame's +z", {kPositive}),
      number<C>("radius", RCMSIM_MEMBER(radius), "m", "< `length`; shaft radius", {kPositive}),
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
                "radial gap between the trocar ring and the shaft", {kNonNegative}),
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
    i.key = section + "." + s.key;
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
  appendInfo(out, "kinematic", detail::kinematicSettings());
  appendInfo(out, "control", detail::controlSettings());
  appendInfo(out, "physics", detail::physicsSettings());
  appendInfo(out, "tool", detail::toolSettings());
  appendInfo(out, "trocar", detail::trocarSettings());
  appendInfo(out, "watchdog", detail::watchdogSettings());
  appendInfo(out, "output", detail::outputSettings());
  appendInfo(out, "sensing", detail::sensingSettings());
  appendInfo(out, "disturbance", detail::disturbanceSettings());
  appendInfo(out, "expect", detail::expectSettings());
  return out;
}

std::vector<std::string> settingsSections() {
  std::vector<std::string> out;
  for (const SettingInfo& i : settingsTable()) {
    const std::string section = i.key.substr(0, i.key.find('.'));
    if (out.empty() || out.back() != section) out.push_back(section);
  }
  return out;
}

std::string settingsMarkdown(const std::string& section) {
  std::string md =
      "| key | unit | default | range / meaning |\n|-----|------|---------|-----------------|\n";
  for (const SettingInfo& i : settingsTable()) {
    if (i.key.rfind(section + ".", 0) != 0) continue;
    md += "| `" + i.key.substr(section.size() + 1) + "` | " + i.unit + " | " + i.default_text +
          " | " + (i.range.empty() ? "" : i.range + "; ") + i.doc + " |\n";
  }
  return md;
}

}  // namespace rcmsim::scenario
