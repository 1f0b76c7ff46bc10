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
  return s;
}

template <typename C>
Setting<C> number(const char* key, double C::*m, const char* unit, const char* doc,
                  std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  const std::string u = readUnit(unit);
  s.read = [m, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    c.*m = readDouble(ctx, n, k, u);
  };
  s.text = [m](const C& c) { return yamlNumber(c.*m); };
  s.number = [m](const C& c) { return std::optional<double>(c.*m); };
  return s;
}

// a number that may be left unset; `used` gives the value used then (written to YAML)
template <typename C>
Setting<C> optionalNumber(const char* key, std::optional<double> C::*m, double (*used)(const C&),
                          const char* default_doc, const char* unit, const char* doc,
                          std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.default_doc = default_doc;
  const std::string u = readUnit(unit);
  s.read = [m, u](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    c.*m = readDouble(ctx, n, k, u);
  };
  s.text = [used](const C& c) { return yamlNumber(used(c)); };
  s.number = [m](const C& c) { return c.*m; };
  return s;
}

template <typename C>
Setting<C> integer(const char* key, int C::*m, const char* unit, const char* doc,
                   std::vector<Rule> rules) {
  Setting<C> s = base<C>(key, unit, doc, std::move(rules));
  s.comment_unit = false;
  s.read = [m](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    c.*m = readInt(ctx, n, k);
  };
  s.text = [m](const C& c) { return std::to_string(c.*m); };
  s.number = [m](const C& c) { return std::optional<double>(static_cast<double>(c.*m)); };
  return s;
}

template <typename C, typename E>
Setting<C> choice(const char* key, E C::*m, const char* doc) {
  Setting<C> s = base<C>(key, "", doc, {});
  s.read = [m](const YamlContext& ctx, const YAML::Node& n, const std::string& k, C& c) {
    c.*m = readEnum<E>(ctx, n, k, enumChoices<E>());
  };
  s.text = [m](const C& c) { return std::string(enumName(c.*m)); };
  const auto names = enumChoices<E>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    s.choices += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + ("`" + names[i].first + "`");
  }
  s.number = [](const C&) { return std::optional<double>(); };
  return s;
}

const Rule kPositive{Rule::kPositive};
const Rule kNonNegative{Rule::kNonNegative};
const Rule kNegative{Rule::kNegative};
const Rule kEulerStable{Rule::kEulerStable};
Rule atMost(double a) { return {Rule::kAtMost, a}; }
Rule inRange(double a, double b) { return {Rule::kInRange, a, b}; }
Rule openClosed(double a, double b) { return {Rule::kOpenClosed, a, b}; }
Rule intRange(double a, double b) { return {Rule::kIntRange, a, b}; }

double kTaskUsed(const ControlConfig& c) { return c.augmentedKTask(); }
double kRcmUsed(const ControlConfig& c) { return c.augmentedKRcm(); }

}  // namespace

const std::vector<Setting<ControlConfig>>& controlSettings() {
  using C = ControlConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("period", &C::period, "s", "control period", {kPositive, atMost(1.0)}),
      number<C>("lambda", &C::lambda, "1/s", "alignment (RCM) gain", {kPositive, kEulerStable}),
      number<C>("approach_gain", &C::approach_gain, "1/s",
                "tip-to-incision gain in the approach phase", {kPositive, kEulerStable}),
      number<C>("entry_alignment_gain", &C::entry_alignment_gain, "1/s",
                
                "during the approach, turns the tool about the incision point onto the path's first segment, so that the insertion starts along the path (a rotation about R lies in the alignment task's null space); 0 turns it off (the paper's approach)",
                {kNonNegative, kEulerStable}),
      number<C>("beta", &C::beta, "1/s", "return-to-path gain", {kNegative, kEulerStable}),
      number<C>("v_tissue", &C::v_tissue, "m/s", "tip speed along the path", {kPositive}),
      number<C>("approach_tolerance", &C::approach_tolerance, "m",
                "the approach ends when the tip is this close to the incision point", {kPositive}),
      choice<C>("nullspace", &C::nullspace,
                
                "how the alignment task's null-space projector is built"),
      number<C>("damping", &C::damping, "m",
                
                "largest damping mu of the damped least-squares inverse J^T (J J^T + mu^2 I)^-1, reached at a singular Jacobian; mu is 0 while the smallest singular value of J is above 0.05 and grows smoothly below it (0: plain pseudo-inverse; mixed units of J)",
                {kNonNegative}),
      number<C>("joint_limit_gain", &C::joint_limit_gain, "1/s",
                
                "joint-limit avoidance (secondary task); 0 turns it off", {kNonNegative, kEulerStable}),
      choice<C>("limits", &C::limits,
                
                "`enforce`: every joint command respects the velocity, acceleration and jerk limits from rest (the path speed is time-scaled, the approach capped, a per-joint safety net last); `report`: the paper's unlimited controller, the limits only measured. See docs/command-limits.md"),
      number<C>("max_tip_speed", &C::max_tip_speed, "m/s",
                "approach (enforce): the tip's speed cap", {kPositive}),
      number<C>("max_tool_angular_speed", &C::max_tool_angular_speed, "rad/s",
                "approach (enforce): the tool's angular speed cap", {kPositive}),
      number<C>("corner_tolerance", &C::corner_tolerance, "m",
                
                "enforce: the largest cut of a path vertex by the tip while its velocity turns there; the tip slows through each vertex as much as the joint limits need for it",
                {kPositive}),
      choice<C>("incision_estimate", &C::incision_estimate,
                
                "`nominal`: the incision point is `trocar.position` (+ `disturbance.registration_error`), fixed; `measured` (dynamic only): the trocar's centre read each step (see `sensing`), its velocity fed forward; docs/disturbances.md"),
      choice<C>("method", &C::method, 
                "the insertion law: `task_priority` (the paper), `augmented_jacobian` (Aghakhani et al. 2013), `weighted` (soft priority); the approach, phases, limits and metrics are shared. docs/controllers.md"),
      optionalNumber<C>("augmented.k_task", &C::augmented_k_task, &kTaskUsed, "`-beta`", "1/s",
                        
                "`augmented_jacobian` only: the tip's return-to-path gain (the path follower's beta is `-k_task`)",
                        {kPositive, kEulerStable}),
      optionalNumber<C>("augmented.k_rcm", &C::augmented_k_rcm, &kRcmUsed, "`lambda`", "1/s",
                        
                "`augmented_jacobian` only: the RCM point converges as `exp(-k_rcm t)`",
                        {kPositive, kEulerStable}),
      number<C>("augmented.damping", &C::augmented_damping, "m",
                
                "`augmented_jacobian` only: damping of the augmented Jacobian below this smallest singular value (about the tip's depth past the incision)",
                {kPositive, atMost(0.1)}),
      number<C>("weighted.w_rcm", &C::weighted_w_rcm, "", 
                "`weighted` only: weight of the RCM task",
                {kPositive, atMost(1e6)}),
      number<C>("weighted.w_path", &C::weighted_w_path, "",
                
                "`weighted` only: weight of the tip-velocity task", {kPositive, atMost(1e6)}),
      number<C>("weighted.damping", &C::weighted_damping, "m",
                
                "`weighted` only: Tikhonov damping of the weighted solve", {kPositive}),
  };
  return s;
}

const std::vector<Setting<SensingConfig>>& sensingSettings() {
  using C = SensingConfig;
  static const std::vector<Setting<C>> s = {
      number<C>("trocar_delay", &C::trocar_delay, "s",
                
                "a whole number of `control.period`s; age of the trocar reading (`incision_estimate: measured` only)",
                {inRange(0.0, 1.0)}),
      number<C>("trocar_noise_std", &C::trocar_noise_std, "m",
                
                "white noise per axis on the trocar reading (`measured` only)", {inRange(0.0, 0.01)}),
      number<C>("trocar_filter", &C::trocar_filter, "s",
                
                "at least 2 control periods; time constant of the alpha-beta tracker that turns the readings into the estimate's position and velocity (`measured` only)",
                {openClosed(0.0, 1.0)}),
      number<C>("joint_noise_std", &C::joint_noise_std, "rad",
                "white noise on each measured joint angle", {inRange(0.0, 0.1)}),
      // its range depends on control.period: checked with the other cross-key rules
      number<C>("joint_filter_cutoff", &C::joint_filter_cutoff, "Hz",
                
                "in [0, 0.5 / `control.period`]; 0: the controller reads the (noisy) joints as they are; else a complementary filter: the estimate is predicted with the applied command and corrected towards the reading with this bandwidth",
                {}),
      integer<C>("command_delay", &C::command_delay, "control periods",
                 "periods before a command reaches the servos", {intRange(0, 1000)}),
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
    i.unit = is_enum ? "enum" : (s.unit.empty() ? "1" : s.unit);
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
  appendInfo(out, "control", detail::controlSettings());
  appendInfo(out, "sensing", detail::sensingSettings());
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
