#include "rcmsim/scenario/scenario_loader.hpp"

#include "rcmsim/io/input_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "message_format.hpp"
#include "settings.hpp"
#include "yaml_reader.hpp"

namespace rcmsim::scenario {
namespace {

using detail::checkKeys;
using detail::childKey;
using detail::indexKey;
using detail::YamlContext;

// ---- overrides: set a key path in the YAML tree to a YAML value ----------------------------

struct KeySegment {
  std::string name;      // map key (when !is_index)
  std::size_t index{0};  // sequence index (when is_index)
  bool is_index{false};
};

std::vector<KeySegment> splitKeyPath(const std::string& key) {
  const auto bad = [&](const std::string& why) {
    throw ScenarioError("--param", key, "malformed key path: " + why);
  };
  std::vector<KeySegment> segments;
  std::size_t i = 0;
  while (i < key.size()) {
    if (key[i] == '[') {
      const auto close = key.find(']', i);
      if (close == std::string::npos || close == i + 1 || segments.empty()) bad("bad [index]");
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.find_first_not_of("0123456789") != std::string::npos) bad("bad [index]");
      std::size_t index = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (r.ec != std::errc() || index > 1000000) {
        bad("index [" + digits + "] is out of range (at most 1000000)");
      }
      segments.push_back({"", index, true});
      i = close + 1;
      if (i < key.size() && key[i] == '.') {
        ++i;
        if (i == key.size()) bad("ends with '.'");
      }
      continue;
    }
    const auto end = key.find_first_of(".[", i);
    const std::string name = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (name.empty()) bad("empty name");
    segments.push_back({name, 0, false});
    if (end == std::string::npos) break;
    i = end;
    if (key[i] == '.') {
      ++i;
      if (i == key.size()) bad("ends with '.'");
    }
  }
  return segments;
}

// the default of a list-valued key, as a YAML sequence (undefined for keys without one)
YAML::Node defaultSequence(const std::string& key) {
  const Scenario d;
  auto seq = [](const auto& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (int i = 0; i < static_cast<int>(v.size()); ++i) n.push_back(v[i]);
    return n;
  };
  if (key == "robot.initial_q") return seq(d.robot.initial_q);
  if (key == "robot.limits.acceleration") return seq(d.robot.acceleration_limits);
  if (key == "robot.limits.jerk") return seq(d.robot.jerk_limits);
  if (key == "trocar.position") return seq(d.trocar.position);
  if (key == "trocar.normal") return seq(d.trocar.normal);
  if (key == "robot.joint_friction") return seq(d.robot.joint_friction);
  if (key == "disturbance.trocar_motion.amplitude") return seq(d.disturbance.trocar_motion.amplitude);
  if (key == "disturbance.registration_error") return seq(d.disturbance.registration_error);
  if (key == "output.free_camera.lookat") return seq(d.output.free_camera.lookat);
  return YAML::Node(YAML::NodeType::Sequence);
}

void applyOverride(const YamlContext& ctx, YAML::Node root, const ParamOverride& o) {
  const std::vector<KeySegment> segments = splitKeyPath(o.key);
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    ctx.fail(o.key, "'" + o.value + "' is not a YAML value: " + e.msg);
  }

  // walk (and create) the maps down to the parent of the last segment
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const KeySegment& seg = segments[i];
    const bool last = i + 1 == segments.size();
    if (seg.is_index) {
      if (!cur.IsSequence() || seg.index >= cur.size()) {
        ctx.fail(o.key, "cannot set: " + walked + " has no element " + std::to_string(seg.index));
      }
      walked = indexKey(walked, seg.index);
      if (last) {
        cur[seg.index] = value;
        return;
      }
      YAML::Node next = cur[seg.index];
      cur.reset(next);
    } else {
      if (!cur.IsMap()) {
        ctx.fail(o.key, "cannot set: " + (walked.empty() ? std::string("the file") : walked) +
                            " is not a map");
      }
      walked = childKey(walked, seg.name);
      if (last) {
        cur[seg.name] = value;
        return;
      }
      YAML::Node next = cur[seg.name];
      if (!next.IsDefined() || next.IsNull()) {
        // an element of a list the file leaves at its default: start from that default
        const bool indexed = segments[i + 1].is_index;
        next = indexed ? defaultSequence(walked) : YAML::Node(YAML::NodeType::Map);
      }
      cur.reset(next);
    }
  }
}

// ---- sections ----------------------------------------------------------------------------

// the top-level keys: the table's, then the sections
std::vector<std::string> rootKeys() {
  std::vector<std::string> keys = detail::settingHeads(detail::topLevelSettings());
  for (const char* section : {"kinematic", "control", "physics", "robot", "tool", "trocar", "path",
                              "watchdog", "output", "expect", "sensing", "disturbance", "patient"}) {
    keys.push_back(section);
  }
  return keys;
}

template <typename F>
void ifPresent(const YAML::Node& map, const char* key, F&& read) {
  const YAML::Node n = map[key];
  if (n.IsDefined()) read(n);
}

template <typename C>
void readSection(const YamlContext& ctx, const YAML::Node& root, const char* section,
                 const std::vector<detail::Setting<C>>& settings, C& c) {
  ifPresent(root, section,
            [&](const YAML::Node& m) { detail::readSettings(ctx, m, section, settings, c); });
}

void readRobot(const YamlContext& ctx, const YAML::Node& m, RobotConfig& r) {
  detail::readSettings(ctx, m, "robot", detail::robotSettings(), r);
  // another arm: the Panda's defaults do not apply
  if (m["urdf"].IsDefined()) {
    if (!m["initial_q"].IsDefined()) {
      r.initial_q_auto = true;
      r.initial_q.resize(0);
    }
    const YAML::Node limits = m["limits"];
    const auto given = [&](const char* key) { return limits.IsDefined() && limits[key].IsDefined(); };
    if (!given("acceleration")) r.acceleration_limits.resize(0);
    if (!given("jerk")) r.jerk_limits.resize(0);
  }
}

// the trocar on the abdomen: its position the surface above patient.port, its normal the
// surface normal unless the file gives one; a trocar.position in the file must be that point
// (a run folder's scenario.yaml writes it), anything else is a contradiction
void placeTrocarOnPatient(const YamlContext& ctx, const YAML::Node& root, Scenario& s) {
  const control::PatientGeometry g = patientGeometry(s);
  try {
    g.validate();
  } catch (const std::invalid_argument&) {
    return;  // Scenario::validate() names the field
  }
  Eigen::Vector3d p_W, n_W;
  if (!g.surfacePoint(s.patient.port, p_W, n_W)) {
    ctx.fail("patient.port",
             detail::formatVector(Eigen::Vector3d(s.patient.port.x(), s.patient.port.y(), 0.0)) +
                 " must lie inside the abdomen's footprint (|x/a|^2 + |y/b|^2 < 1 with "
                 "patient.abdomen.size [a, b, c])",
             root["patient"]["port"]);
  }
  const YAML::Node trocar = root["trocar"];
  if (trocar.IsDefined() && trocar.IsMap() && trocar["position"].IsDefined() &&
      (s.trocar.position - p_W).norm() > 1e-9 * std::max(1.0, p_W.norm())) {
    ctx.fail("trocar.position",
             detail::formatVector(s.trocar.position) + " is not the port " +
                 detail::formatVector(p_W) +
                 " that patient.port places on the abdomen: leave trocar.position out with "
                 "patient.enabled (it is derived)",
             trocar["position"]);
  }
  s.trocar.position = p_W;
  if (!(trocar.IsDefined() && trocar.IsMap() && trocar["normal"].IsDefined())) s.trocar.normal = n_W;
}

Scenario readScenario(const YamlContext& ctx, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) {
    ctx.fail("", "is empty: expected a map with at least a 'path' section");
  }
  checkKeys(ctx, root, "", rootKeys());
  Scenario s;
  detail::readPresentSettings(ctx, root, "", detail::topLevelSettings(), s);
  readSection(ctx, root, "kinematic", detail::kinematicSettings(), s.kinematic);
  readSection(ctx, root, "control", detail::controlSettings(), s.control);
  readSection(ctx, root, "physics", detail::physicsSettings(), s.physics);
  ifPresent(root, "robot", [&](const YAML::Node& m) { readRobot(ctx, m, s.robot); });
  readSection(ctx, root, "tool", detail::toolSettings(), s.tool);
  readSection(ctx, root, "trocar", detail::trocarSettings(), s.trocar);
  const YAML::Node path = root["path"];
  if (!path.IsDefined()) ctx.fail("path", "missing: every scenario needs a path section", root);
  detail::readSettings(ctx, path, "path", detail::pathSettings(), s.path,
                       std::function<std::string(const PathConfig&)>(&detail::pathShape));
  readSection(ctx, root, "watchdog", detail::watchdogSettings(), s.watchdog);
  readSection(ctx, root, "output", detail::outputSettings(), s.output);
  readSection(ctx, root, "sensing", detail::sensingSettings(), s.sensing);
  readSection(ctx, root, "disturbance", detail::disturbanceSettings(), s.disturbance);
  readSection(ctx, root, "patient", detail::patientSettings(), s.patient);
  if (s.patient.enabled) placeTrocarOnPatient(ctx, root, s);
  ifPresent(root, "expect", [&](const YAML::Node& m) {
    if (!m.IsNull()) detail::readSettings(ctx, m, "expect", detail::expectSettings(), s.expect);
  });
  return s;
}

}  // namespace

Scenario loadScenarioFromString(const std::string& yaml, const std::string& source_name,
                                const std::vector<ParamOverride>& overrides) {
  const YamlContext ctx{source_name, overrides};
  Scenario s;
  try {
    // parse, apply the overrides to the tree, then read it like any file
    YAML::Node root;
    try {
      root = YAML::Load(yaml);
    } catch (const YAML::ParserException& e) {
      const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
      throw ScenarioError(source_name, "",
                          "line " + std::to_string(line) + ", column " +
                              std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg,
                          line);
    }
    if (!overrides.empty() && (!root.IsDefined() || root.IsNull())) {
      root = YAML::Node(YAML::NodeType::Map);
    }
    for (const ParamOverride& o : overrides) applyOverride(ctx, root, o);
    s = readScenario(ctx, root);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name, "", std::string("YAML error: ") + e.what());
  }
  s.source = source_name;
  s.overrides = overrides;
  s.validate();
  return s;
}

Scenario loadScenario(const std::string& path, const std::vector<ParamOverride>& overrides) {
  std::string text;
  try {
    text = io::readInputFile(path);
  } catch (const io::InputFileError& e) {
    throw ScenarioError(path, "", "cannot read the scenario file: it " + e.reason());
  }
  return loadScenarioFromString(text, path, overrides);
}

}  // namespace rcmsim::scenario
