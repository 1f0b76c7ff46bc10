#include "yaml_reader.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "did_you_mean.hpp"
#include "message_format.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario::detail {
namespace {

// every section's keys, for "did you mean 'trocar.stiffness'?" when a key sits in the wrong map
const std::vector<std::pair<std::string, std::vector<std::string>>>& allSectionKeys() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> keys = {
      {"kinematic", {"integration"}},
      {"control",
       {"period", "lambda", "approach_gain", "entry_alignment_gain", "beta", "v_tissue",
        "approach_tolerance", "nullspace", "damping", "joint_limit_gain", "limits",
        "max_tip_speed", "max_tool_angular_speed", "corner_tolerance", "incision_estimate",
        "method", "augmented", "weighted"}},
      {"control.augmented", {"k_task", "k_rcm", "damping"}},
      {"control.weighted", {"w_rcm", "w_path", "damping"}},
      {"physics", {"timestep", "integrator"}},
      {"robot", {"initial_q", "limits"}},
      {"robot.limits", {"acceleration", "jerk"}},
      {"tool", {"length", "radius"}},
      {"trocar",
       {"position", "normal", "stiffness", "damping", "clearance", "normal_stiffness",
        "normal_damping"}},
      {"watchdog", {"rcm_error_limit", "trocar_force_limit"}},
      {"output",
       {"video", "plots", "width", "height", "fps", "camera", "free_camera", "side_by_side",
        "log_every"}},
      {"path",
       {"frame", "type", "corner_radius", "points", "file", "entry_depth", "radius", "pitch",
        "turns", "points_per_turn"}},
      {"expect",
       {"rcm_error_max", "rcm_error_rms", "path_error_rms", "path_error_std", "path_error_max",
        "trocar_force_max", "path_progress_min", "admissible", "rcm_drift_slope_max",
        "rcm_drift_ratio_max"}},
  };
  return keys;
}

bool isYamlNan(const std::string& s) { return s == ".nan" || s == ".NaN" || s == ".NAN"; }
bool isYamlInf(const std::string& s) {
  std::string t = s;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == ".inf" || t == ".Inf" || t == ".INF";
}

// a plain scalar that a YAML reader would see as a number (so a quoted one is a string)
bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

}  // namespace

void YamlContext::fail(const std::string& key, const std::string& message,
                       const YAML::Node& node) const {
  const std::string note = overrideNote(overrides, key);
  // a node from an override has the override's own marks, so no file line then
  int line = 0;
  if (note.empty() && node.IsDefined()) {
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) line = mark.line + 1;
  }
  throw ScenarioError(source, key, message + note, line);
}

std::string childKey(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

std::string indexKey(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "no value";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  if (isQuoted(node)) return "the string '" + node.Scalar() + "'";
  return "'" + node.Scalar() + "'";
}

void checkKeys(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
               const std::vector<std::string>& allowed) {
  if (!node.IsMap()) ctx.fail(key, "expected a map of keys, got " + describe(node), node);
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) ctx.fail(key, "map keys must be plain names", kv.first);
    const std::string name = kv.first.Scalar();
    const std::string full = childKey(key, name);
    if (!seen.insert(name).second) ctx.fail(full, "duplicate key", kv.first);
    bool known = false;
    for (const std::string& a : allowed) known = known || a == name;
    if (known) continue;

    // a near miss here, else the same key in another section
    std::string hint;
    if (auto near = closestMatch(name, allowed)) {
      hint = " (did you mean '" + *near + "'?)";
    } else {
      for (const auto& section : allSectionKeys()) {
        if (section.first == key) continue;
        for (const std::string& k : section.second) {
          if (k == name && hint.empty())
            hint = " (did you mean '" + section.first + "." + k + "'?)";
        }
      }
    }
    ctx.fail(full, "unknown key" + hint, kv.first);
  }
}

double readDouble(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
                  const std::string& unit) {
  if (!node.IsScalar() || isQuoted(node)) {
    ctx.fail(key, "expected a number (" + unit + "), got " + describe(node), node);
  }
  const std::string s = node.Scalar();
  if (isYamlNan(s) || isYamlInf(s)) {
    ctx.fail(key, "'" + s + "' must be a finite number (" + unit + ")", node);
  }
  std::string t = s;
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
    ctx.fail(key, "expected a number (" + unit + "), got '" + s + "'", node);
  }
  if (!std::isfinite(v)) ctx.fail(key, "'" + s + "' must be a finite number (" + unit + ")", node);
  return v;
}

int readInt(const YamlContext& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar() || isQuoted(node)) {
    ctx.fail(key, "expected an integer, got " + describe(node), node);
  }
  std::string t = node.Scalar();
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
    ctx.fail(key, "expected an integer, got '" + node.Scalar() + "'", node);
  }
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    ctx.fail(key, "'" + node.Scalar() + "' is out of the integer range", node);
  }
  return static_cast<int>(v);
}

bool readBool(const YamlContext& ctx, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar() && !isQuoted(node)) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  ctx.fail(key, "expected true or false, got " + describe(node), node);
}

std::string readString(const YamlContext& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) ctx.fail(key, "expected a string, got " + describe(node), node);
  return node.Scalar();
}

std::vector<double> readNumbers(const YamlContext& ctx, const YAML::Node& node,
                                const std::string& key, const std::string& unit, int size) {
  if (!node.IsSequence()) {
    ctx.fail(key,
             "expected a sequence of " + (size >= 0 ? std::to_string(size) + " " : "") +
                 "numbers (" + unit + "), got " + describe(node),
             node);
  }
  if (size >= 0 && node.size() != static_cast<std::size_t>(size)) {
    ctx.fail(key,
             "expected " + std::to_string(size) + " values (" + unit + "), got " +
                 std::to_string(node.size()),
             node);
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(readDouble(ctx, node[i], indexKey(key, i), unit));
  }
  return out;
}

Eigen::Vector3d readVector3(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
                            const std::string& unit) {
  const std::vector<double> v = readNumbers(ctx, node, key, unit, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string enumMismatch(const std::string& value, const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string message = "'" + value + "' is not one of " + list;
  if (auto near = closestMatch(value, names)) message += " (did you mean '" + *near + "'?)";
  return message;
}

void readPose(const YamlContext& ctx, const YAML::Node& m, const std::string& key,
              Eigen::Vector3d& xyz, Eigen::Vector3d& rpy) {
  if (!m.IsMap()) ctx.fail(key, "expected a map {xyz: [x, y, z] (m), rpy: [r, p, y] (rad)}", m);
  checkKeys(ctx, m, key, {"xyz", "rpy"});
  if (m["xyz"].IsDefined()) xyz = readVector3(ctx, m["xyz"], key + ".xyz", "m");
  if (m["rpy"].IsDefined()) rpy = readVector3(ctx, m["rpy"], key + ".rpy", "rad");
}

}  // namespace rcmsim::scenario::detail
