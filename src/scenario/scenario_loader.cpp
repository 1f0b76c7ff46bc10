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

void readPose(const YamlContext& ctx, const YAML::Node& m, const std::string& key, PoseConfig& p) {
  if (!m.IsMap()) ctx.fail(key, "expected a map {xyz: [x, y, z] (m), rpy: [r, p, y] (rad)}", m);
  checkKeys(ctx, m, key, {"xyz", "rpy"});
  ifPresent(m, "xyz", [&](const YAML::Node& n) { p.xyz = readVector3(ctx, n, key + ".xyz", "m"); });
  ifPresent(m, "rpy", [&](const YAML::Node& n) { p.rpy = readVector3(ctx, n, key + ".rpy", "rad"); });
}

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
  checkKeys(ctx, m, "disturbance", {"trocar_motion", "registration_error"});
  ifPresent(m, "trocar_motion", [&](const YAML::Node& tm) {
    checkKeys(ctx, tm, "disturbance.trocar_motion", {"amplitude", "frequency", "phase"});
    ifPresent(tm, "amplitude", [&](const YAML::Node& n) {
      d.trocar_motion.amplitude = readVector3(ctx, n, "disturbance.trocar_motion.amplitude", "m");
    });
    ifPresent(tm, "frequency", [&](const YAML::Node& n) {
      d.trocar_motion.frequency = readDouble(ctx, n, "disturbance.trocar_motion.frequency", "Hz");
    });
    ifPresent(tm, "phase", [&](const YAML::Node& n) {
      d.trocar_motion.phase = readDouble(ctx, n, "disturbance.trocar_motion.phase", "rad");
    });
  });
  ifPresent(m, "registration_error", [&](const YAML::Node& n) {
    d.registration_error = readVector3(ctx, n, "disturbance.registration_error", "m");
  });
}

void readTrocar(const YamlContext& ctx, const YAML::Node& m, TrocarConfig& t) {
  checkKeys(ctx, m, "trocar",
            {"position", "normal", "stiffness", "damping", "clearance", "normal_stiffness",
             "normal_damping"});
  ifPresent(m, "position",
            [&](const YAML::Node& n) { t.position = readVector3(ctx, n, "trocar.position", "m"); });
  ifPresent(m, "normal", [&](const YAML::Node& n) {
    t.normal = readVector3(ctx, n, "trocar.normal", "1");
    if (!(t.normal.norm() > 1e-9)) {
      ctx.fail("trocar.normal", "[0, 0, 0] must be a non-zero vector (it is normalised on load)",
               n);
    }
    t.normal.normalize();
  });
  ifPresent(m, "stiffness", [&](const YAML::Node& n) {
    t.stiffness = readDouble(ctx, n, "trocar.stiffness", "N/m");
  });
  ifPresent(m, "damping", [&](const YAML::Node& n) {
    t.damping = readDouble(ctx, n, "trocar.damping", "N s/m");
  });
  ifPresent(m, "clearance", [&](const YAML::Node& n) {
    t.clearance = readDouble(ctx, n, "trocar.clearance", "m");
  });
  ifPresent(m, "normal_stiffness", [&](const YAML::Node& n) {
    t.normal_stiffness = readDouble(ctx, n, "trocar.normal_stiffness", "N/m");
  });
  ifPresent(m, "normal_damping", [&](const YAML::Node& n) {
    t.normal_damping = readDouble(ctx, n, "trocar.normal_damping", "N s/m");
  });
}

void readOutput(const YamlContext& ctx, const YAML::Node& m, OutputConfig& o) {
  checkKeys(ctx, m, "output",
            {"video", "plots", "width", "height", "fps", "camera", "free_camera", "side_by_side",
             "log_every"});
  ifPresent(m, "video", [&](const YAML::Node& n) { o.video = readBool(ctx, n, "output.video"); });
  ifPresent(m, "plots", [&](const YAML::Node& n) { o.plots = readBool(ctx, n, "output.plots"); });
  ifPresent(m, "width", [&](const YAML::Node& n) { o.width = readInt(ctx, n, "output.width"); });
  ifPresent(m, "height", [&](const YAML::Node& n) { o.height = readInt(ctx, n, "output.height"); });
  ifPresent(m, "fps", [&](const YAML::Node& n) { o.fps = readInt(ctx, n, "output.fps"); });
  ifPresent(m, "camera", [&](const YAML::Node& n) {
    o.camera = readEnum<CameraView>(ctx, n, "output.camera", enumChoices<CameraView>());
  });
  ifPresent(m, "free_camera", [&](const YAML::Node& fc) {
    checkKeys(ctx, fc, "output.free_camera", {"lookat", "distance", "azimuth", "elevation"});
    FreeCameraConfig& f = o.free_camera;
    ifPresent(fc, "lookat", [&](const YAML::Node& n) {
      f.lookat = readVector3(ctx, n, "output.free_camera.lookat", "m");
    });
    ifPresent(fc, "distance", [&](const YAML::Node& n) {
      f.distance = readDouble(ctx, n, "output.free_camera.distance", "m");
    });
    ifPresent(fc, "azimuth", [&](const YAML::Node& n) {
      f.azimuth = readDouble(ctx, n, "output.free_camera.azimuth", "deg");
    });
    ifPresent(fc, "elevation", [&](const YAML::Node& n) {
      f.elevation = readDouble(ctx, n, "output.free_camera.elevation", "deg");
    });
  });
  ifPresent(m, "side_by_side",
            [&](const YAML::Node& n) { o.side_by_side = readBool(ctx, n, "output.side_by_side"); });
  ifPresent(m, "log_every",
            [&](const YAML::Node& n) { o.log_every = readInt(ctx, n, "output.log_every"); });
}

void readExpect(const YamlContext& ctx, const YAML::Node& m, ExpectConfig& e) {
  const std::vector<std::pair<const char*, std::optional<double>*>> fields = {
      {"rcm_error_max", &e.rcm_error_max},        {"rcm_error_rms", &e.rcm_error_rms},
      {"path_error_rms", &e.path_error_rms},      {"path_error_std", &e.path_error_std},
      {"path_error_max", &e.path_error_max},      {"trocar_force_max", &e.trocar_force_max},
      {"path_progress_min", &e.path_progress_min},
      {"rcm_error_trocar_max", &e.rcm_error_trocar_max},
      {"rcm_drift_slope_max", &e.rcm_drift_slope_max},
      {"rcm_drift_ratio_max", &e.rcm_drift_ratio_max}};
  std::vector<std::string> names;
  for (const auto& f : fields) names.emplace_back(f.first);
  names.emplace_back("admissible");
  checkKeys(ctx, m, "expect", names);
  ifPresent(m, "admissible",
            [&](const YAML::Node& n) { e.admissible = readBool(ctx, n, "expect.admissible"); });
  for (const auto& f : fields) {
    const std::string key = f.first;
    const char* unit = key == "trocar_force_max"      ? "N"
                       : key == "path_progress_min"   ? "fraction"
                       : key == "rcm_drift_slope_max" ? "m/s"
                       : key == "rcm_drift_ratio_max" ? "ratio"
                                                      : "m";
    ifPresent(m, f.first,
              [&](const YAML::Node& n) { *f.second = readDouble(ctx, n, "expect." + key, unit); });
  }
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
    checkKeys(ctx, m, "kinematic", {"integration"});
    ifPresent(m, "integration", [&](const YAML::Node& n) {
      s.kinematic.integration = readEnum<KinematicIntegration>(ctx, n, "kinematic.integration", enumChoices<KinematicIntegration>());
    });
  });
  ifPresent(root, "duration",
            [&](const YAML::Node& n) { s.duration = readDouble(ctx, n, "duration", "s"); });
  ifPresent(root, "control", [&](const YAML::Node& m) { readControl(ctx, m, s.control); });
  ifPresent(root, "physics", [&](const YAML::Node& m) {
    checkKeys(ctx, m, "physics", {"timestep", "integrator", "servo_bandwidth"});
    ifPresent(m, "servo_bandwidth", [&](const YAML::Node& n) {
      s.physics.servo_bandwidth = readDouble(ctx, n, "physics.servo_bandwidth", "rad/s");
    });
    ifPresent(m, "timestep", [&](const YAML::Node& n) {
      s.physics.timestep = readDouble(ctx, n, "physics.timestep", "s");
    });
    ifPresent(m, "integrator", [&](const YAML::Node& n) {
      s.physics.integrator = readEnum<PhysicsIntegrator>(ctx, n, "physics.integrator", enumChoices<PhysicsIntegrator>());
    });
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
    ifPresent(m, "base_pose", [&](const YAML::Node& n) { readPose(ctx, n, "robot.base_pose", s.robot.base_pose); });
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
    checkKeys(ctx, m, "tool", {"length", "radius", "mount"});
    ifPresent(m, "mount", [&](const YAML::Node& n) { readPose(ctx, n, "tool.mount", s.tool.mount); });
    ifPresent(m, "length",
              [&](const YAML::Node& n) { s.tool.length = readDouble(ctx, n, "tool.length", "m"); });
    ifPresent(m, "radius",
              [&](const YAML::Node& n) { s.tool.radius = readDouble(ctx, n, "tool.radius", "m"); });
  });
  ifPresent(root, "trocar", [&](const YAML::Node& m) { readTrocar(ctx, m, s.trocar); });
  const YAML::Node path = root["path"];
  if (!path.IsDefined()) ctx.fail("path", "missing: every scenario needs a path section", root);
  readPath(ctx, path, ctx.source, s.path);
  ifPresent(root, "watchdog", [&](const YAML::Node& m) {
    checkKeys(ctx, m, "watchdog", {"rcm_error_limit", "trocar_force_limit"});
    ifPresent(m, "rcm_error_limit", [&](const YAML::Node& n) {
      s.watchdog.rcm_error_limit = readDouble(ctx, n, "watchdog.rcm_error_limit", "m");
    });
    ifPresent(m, "trocar_force_limit", [&](const YAML::Node& n) {
      s.watchdog.trocar_force_limit = readDouble(ctx, n, "watchdog.trocar_force_limit", "N");
    });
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
