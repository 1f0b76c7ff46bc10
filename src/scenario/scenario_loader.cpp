#include "rcmsim/scenario/scenario_loader.hpp"

#include "rcmsim/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/scenario/path_csv.hpp"
#include "settings.hpp"
#include "yaml_reader.hpp"

namespace rcmsim::scenario {
namespace {

using detail::checkKeys;
using detail::childKey;
using detail::indexKey;
using detail::readBool;
using detail::readDouble;
using detail::readEnum;
using detail::readInt;
using detail::readString;
using detail::readVector3;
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
      segments.push_back({"", static_cast<std::size_t>(std::stoul(digits)), true});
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

const std::vector<std::string> kRootKeys = {
    "name", "mode",   "kinematic", "duration", "control", "physics", "robot",
    "tool", "trocar", "path",      "watchdog", "output",  "expect", "sensing", "disturbance",
    "seed"};

control::JointVector toJoints(const std::vector<double>& v) {
  control::JointVector q(static_cast<Eigen::Index>(std::min<std::size_t>(v.size(), control::kMaxArmDof)));
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = v[static_cast<std::size_t>(i)];
  return q;
}

// a per-joint list: 6 or 7 entries (its match with the arm is checked once the URDF is read)
void checkJointCount(const YamlContext& ctx, const YAML::Node& n, const std::string& key,
                     const control::JointVector& v) {
  if (n.size() < static_cast<std::size_t>(control::kMinArmDof) ||
      n.size() > static_cast<std::size_t>(control::kMaxArmDof)) {
    ctx.fail(key, "expected one value per arm joint (6 or 7), got " + std::to_string(n.size()), n);
  }
  (void)v;
}

template <typename F>
void ifPresent(const YAML::Node& map, const char* key, F&& read);

template <typename F>
void ifPresent(const YAML::Node& map, const char* key, F&& read) {
  const YAML::Node n = map[key];
  if (n.IsDefined()) read(n);
}

void readControl(const YamlContext& ctx, const YAML::Node& m, ControlConfig& c) {
  detail::readSettings(ctx, m, "control", detail::controlSettings(), c);
}

void readSensing(const YamlContext& ctx, const YAML::Node& m, SensingConfig& c) {
  detail::readSettings(ctx, m, "sensing", detail::sensingSettings(), c);
}

void readDisturbance(const YamlContext& ctx, const YAML::Node& m, DisturbanceConfig& d) {
  detail::readSettings(ctx, m, "disturbance", detail::disturbanceSettings(), d);
}

void readTrocar(const YamlContext& ctx, const YAML::Node& m, TrocarConfig& t) {
  detail::readSettings(ctx, m, "trocar", detail::trocarSettings(), t);
}

void readOutput(const YamlContext& ctx, const YAML::Node& m, OutputConfig& o) {
  detail::readSettings(ctx, m, "output", detail::outputSettings(), o);
}

void readExpect(const YamlContext& ctx, const YAML::Node& m, ExpectConfig& e) {
  detail::readSettings(ctx, m, "expect", detail::expectSettings(), e);
}

void readPath(const YamlContext& ctx, const YAML::Node& m, const std::string& source,
              PathConfig& p) {
  checkKeys(ctx, m, "path",
            {"frame", "type", "corner_radius", "points", "file", "entry_depth", "radius", "pitch",
             "turns", "points_per_turn"});
  ifPresent(m, "frame", [&](const YAML::Node& n) {
    p.frame = readEnum<PathFrame>(ctx, n, "path.frame", enumChoices<PathFrame>());
  });
  ifPresent(m, "corner_radius", [&](const YAML::Node& n) {
    p.corner_radius = readDouble(ctx, n, "path.corner_radius", "m");
  });
  ifPresent(m, "type", [&](const YAML::Node& n) {
    p.type = readEnum<PathType>(ctx, n, "path.type", enumChoices<PathType>());
  });

  // keys of another path type are errors, not silently ignored
  std::vector<std::string> used;
  switch (p.type) {
    case PathType::kPolyline:
      used = {"points"};
      break;
    case PathType::kCsv:
      used = {"file"};
      break;
    case PathType::kHelix:
      used = {"entry_depth", "radius", "pitch", "turns", "points_per_turn"};
      break;
    case PathType::kCircle:
      used = {"entry_depth", "radius", "turns", "points_per_turn"};
      break;
  }
  for (const auto& kv : m) {
    const std::string name = kv.first.Scalar();
    if (name == "frame" || name == "type" || name == "corner_radius") continue;
    bool ok = false;
    for (const std::string& u : used) ok = ok || u == name;
    if (!ok) {
      std::string list = "frame, type, corner_radius";
      for (const std::string& u : used) list += ", " + u;
      ctx.fail("path." + name,
               std::string("is not a key of path.type '") + toString(p.type) +
                   "' (its keys: " + list + ")",
               kv.first);
    }
  }

  switch (p.type) {
    case PathType::kPolyline: {
      const YAML::Node pts = m["points"];
      if (!pts.IsDefined()) ctx.fail("path.points", "missing (required for path.type polyline)", m);
      if (!pts.IsSequence()) {
        ctx.fail("path.points",
                 "expected a sequence of [x, y, z] points (m), got " + detail::describe(pts), pts);
      }
      p.points.clear();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        p.points.push_back(readVector3(ctx, pts[i], indexKey("path.points", i), "m"));
      }
      break;
    }
    case PathType::kCsv: {
      const YAML::Node f = m["file"];
      if (!f.IsDefined()) ctx.fail("path.file", "missing (required for path.type csv)", m);
      p.file = readString(ctx, f, "path.file");
      const std::filesystem::path file(p.file);
      p.file_resolved = file.is_absolute()
                            ? p.file
                            : (std::filesystem::path(source).parent_path() / file).string();
      p.points = readPathCsv(p.file_resolved, source);
      break;
    }
    case PathType::kHelix:
    case PathType::kCircle: {
      HelixConfig& h = p.helix;
      ifPresent(m, "entry_depth", [&](const YAML::Node& n) {
        h.entry_depth = readDouble(ctx, n, "path.entry_depth", "m");
      });
      ifPresent(m, "radius",
                [&](const YAML::Node& n) { h.radius = readDouble(ctx, n, "path.radius", "m"); });
      ifPresent(m, "pitch", [&](const YAML::Node& n) {
        h.pitch = readDouble(ctx, n, "path.pitch", "m per turn");
      });
      ifPresent(m, "turns",
                [&](const YAML::Node& n) { h.turns = readDouble(ctx, n, "path.turns", "turns"); });
      ifPresent(m, "points_per_turn", [&](const YAML::Node& n) {
        h.points_per_turn = readInt(ctx, n, "path.points_per_turn");
      });
      break;
    }
  }
}

Scenario readScenario(const YamlContext& ctx, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull()) {
    ctx.fail("", "is empty: expected a map with at least a 'path' section");
  }
  checkKeys(ctx, root, "", kRootKeys);
  Scenario s;
  ifPresent(root, "name", [&](const YAML::Node& n) { s.name = readString(ctx, n, "name"); });
  ifPresent(root, "mode", [&](const YAML::Node& n) {
    s.mode = readEnum<Mode>(ctx, n, "mode", enumChoices<Mode>());
  });
  ifPresent(root, "kinematic", [&](const YAML::Node& m) {
    detail::readSettings(ctx, m, "kinematic", detail::kinematicSettings(), s.kinematic);
  });
  ifPresent(root, "duration",
            [&](const YAML::Node& n) { s.duration = readDouble(ctx, n, "duration", "s"); });
  ifPresent(root, "control", [&](const YAML::Node& m) { readControl(ctx, m, s.control); });
  ifPresent(root, "physics", [&](const YAML::Node& m) {
    detail::readSettings(ctx, m, "physics", detail::physicsSettings(), s.physics);
  });
  ifPresent(root, "robot", [&](const YAML::Node& m) {
    checkKeys(ctx, m, "robot",
              {"urdf", "base_link", "tip_link", "package_path", "initial_q", "base_pose", "limits",
               "joint_friction"});
    const auto relativeToScenario = [&](const std::string& p) {
      const std::filesystem::path f(p);
      return (f.is_absolute() ? f : std::filesystem::path(ctx.source).parent_path() / f).lexically_normal().string();
    };
    bool custom = false;
    ifPresent(m, "urdf", [&](const YAML::Node& n) {
      s.robot.urdf = readString(ctx, n, "robot.urdf");
      if (s.robot.urdf.empty()) ctx.fail("robot.urdf", "expected a path to a URDF file, got ''", n);
      s.robot.urdf_resolved = relativeToScenario(s.robot.urdf);
      custom = true;
    });
    ifPresent(m, "base_link",
              [&](const YAML::Node& n) { s.robot.base_link = readString(ctx, n, "robot.base_link"); });
    ifPresent(m, "tip_link",
              [&](const YAML::Node& n) { s.robot.tip_link = readString(ctx, n, "robot.tip_link"); });
    ifPresent(m, "package_path", [&](const YAML::Node& n) {
      const YAML::Node list = n.IsScalar() ? YAML::Node(std::vector<std::string>{n.Scalar()}) : n;
      if (!list.IsSequence()) ctx.fail("robot.package_path", "expected a list of folders", n);
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string d = readString(ctx, list[i], "robot.package_path[" + std::to_string(i) + "]");
        s.robot.package_path.push_back(d);
        s.robot.package_path_resolved.push_back(relativeToScenario(d));
      }
    });
    ifPresent(m, "base_pose", [&](const YAML::Node& n) { detail::readPose(ctx, n, "robot.base_pose", s.robot.base_pose.xyz, s.robot.base_pose.rpy); });
    ifPresent(m, "joint_friction", [&](const YAML::Node& n) {
      if (n.IsScalar()) {
        s.robot.joint_friction_all = readDouble(ctx, n, "robot.joint_friction", "N m");
      } else {
        s.robot.joint_friction = toJoints(detail::readNumbers(ctx, n, "robot.joint_friction", "N m", -1));
        checkJointCount(ctx, n, "robot.joint_friction", s.robot.joint_friction);
      }
    });
    bool q_given = false, acc_given = false, jerk_given = false;
    ifPresent(m, "initial_q", [&](const YAML::Node& n) {
      q_given = true;
      if (n.IsScalar() && n.Scalar() == "auto") {
        s.robot.initial_q_auto = true;
        s.robot.initial_q.resize(0);
        return;
      }
      if (!n.IsSequence()) {
        ctx.fail("robot.initial_q", "expected a list of joint angles (rad) or auto", n);
      }
      s.robot.initial_q = toJoints(detail::readNumbers(ctx, n, "robot.initial_q", "rad", -1));
      checkJointCount(ctx, n, "robot.initial_q", s.robot.initial_q);
    });
    ifPresent(m, "limits", [&](const YAML::Node& lm) {
      checkKeys(ctx, lm, "robot.limits", {"acceleration", "jerk"});
      ifPresent(lm, "acceleration", [&](const YAML::Node& n) {
        acc_given = true;
        s.robot.acceleration_limits =
            toJoints(detail::readNumbers(ctx, n, "robot.limits.acceleration", "rad/s^2", -1));
        checkJointCount(ctx, n, "robot.limits.acceleration", s.robot.acceleration_limits);
      });
      ifPresent(lm, "jerk", [&](const YAML::Node& n) {
        jerk_given = true;
        s.robot.jerk_limits = toJoints(detail::readNumbers(ctx, n, "robot.limits.jerk", "rad/s^3", -1));
        checkJointCount(ctx, n, "robot.limits.jerk", s.robot.jerk_limits);
      });
    });
    // another arm: the Panda's defaults do not apply
    if (custom) {
      if (!q_given) {
        s.robot.initial_q_auto = true;
        s.robot.initial_q.resize(0);
      }
      if (!acc_given) s.robot.acceleration_limits.resize(0);
      if (!jerk_given) s.robot.jerk_limits.resize(0);
    }
  });
  ifPresent(root, "tool", [&](const YAML::Node& m) {
    detail::readSettings(ctx, m, "tool", detail::toolSettings(), s.tool);
  });
  ifPresent(root, "trocar", [&](const YAML::Node& m) { readTrocar(ctx, m, s.trocar); });
  const YAML::Node path = root["path"];
  if (!path.IsDefined()) ctx.fail("path", "missing: every scenario needs a path section", root);
  readPath(ctx, path, ctx.source, s.path);
  ifPresent(root, "watchdog", [&](const YAML::Node& m) {
    detail::readSettings(ctx, m, "watchdog", detail::watchdogSettings(), s.watchdog);
  });
  ifPresent(root, "output", [&](const YAML::Node& m) { readOutput(ctx, m, s.output); });
  ifPresent(root, "sensing", [&](const YAML::Node& m) { readSensing(ctx, m, s.sensing); });
  ifPresent(root, "disturbance", [&](const YAML::Node& m) { readDisturbance(ctx, m, s.disturbance); });
  ifPresent(root, "seed", [&](const YAML::Node& n) { s.seed = readInt(ctx, n, "seed"); });
  ifPresent(root, "expect", [&](const YAML::Node& m) {
    if (!m.IsNull()) readExpect(ctx, m, s.expect);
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
