#include "rcmsim/scenario/scenario_yaml.hpp"

#include <charconv>
#include <filesystem>
#include <sstream>

#include "settings.hpp"

namespace rcmsim::scenario {
namespace {

std::string num(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  // YAML reads "1e-05" fine, and "1" as an int, which the loader accepts for doubles
  return s;
}

std::string vec(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string joints(const control::JointVector& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + num(q[i]);
  return s + "]";
}

std::string pose(const PoseConfig& p) { return "{xyz: " + vec(p.xyz) + ", rpy: " + vec(p.rpy) + "}"; }

std::string absolutePath(const std::string& p) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}

std::string quotedYaml(const std::string& text) {
  std::string r = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

}  // namespace

std::string toYaml(const Scenario& s) {
  std::ostringstream y;
  y << "# the scenario as rcmsim ran it: every key, defaults included (SI units; docs/scenario-format.md)\n"
    << "# from: " << s.source << "\n";
  for (const auto& o : s.overrides) y << "# --param " << o.key << "=" << o.value << "\n";
  y << "name: " << s.name << "\n"
    << "mode: " << toString(s.mode) << "\n";
  detail::writeSettings(y, "kinematic", detail::kinematicSettings(), s.kinematic);
  y << "duration: " << num(s.duration) << "  # s\n"
    << "seed: " << s.seed << "\n";
  detail::writeSettings(y, "control", detail::controlSettings(), s.control);
  detail::writeSettings(y, "physics", detail::physicsSettings(), s.physics);
  const RobotConfig& r = s.robot;
  y << "robot:\n";
  // paths absolute, so that the file runs from the run folder
  if (!r.urdf.empty()) y << "  urdf: " << quotedYaml(absolutePath(r.urdf_resolved)) << "\n";
  if (!r.base_link.empty()) y << "  base_link: " << quotedYaml(r.base_link) << "\n";
  if (!r.tip_link.empty()) y << "  tip_link: " << quotedYaml(r.tip_link) << "\n";
  if (!r.package_path_resolved.empty()) {
    y << "  package_path: [";
    for (std::size_t i = 0; i < r.package_path_resolved.size(); ++i) {
      y << (i ? ", " : "") << quotedYaml(absolutePath(r.package_path_resolved[i]));
    }
    y << "]\n";
  }
  y << "  base_pose: " << pose(r.base_pose) << "  # m, rad\n";
  y << "  initial_q: " << (r.initial_q_auto ? std::string("auto") : joints(r.initial_q)) << "  # rad\n";
  if (r.acceleration_limits.size() > 0 || r.jerk_limits.size() > 0) {
    y << "  limits:\n";
    if (r.acceleration_limits.size() > 0) y << "    acceleration: " << joints(r.acceleration_limits) << "  # rad/s^2\n";
    if (r.jerk_limits.size() > 0) y << "    jerk: " << joints(r.jerk_limits) << "  # rad/s^3\n";
  }
  y << "  joint_friction: "
    << (r.joint_friction.size() > 0 ? joints(r.joint_friction) : num(r.joint_friction_all)) << "  # N m\n";
  detail::writeSettings(y, "tool", detail::toolSettings(), s.tool);
  detail::writeSettings(y, "trocar", detail::trocarSettings(), s.trocar);
  detail::writeSettings(y, "watchdog", detail::watchdogSettings(), s.watchdog);
  detail::writeSettings(y, "output", detail::outputSettings(), s.output);
  detail::writeSettings(y, "sensing", detail::sensingSettings(), s.sensing);
  detail::writeSettings(y, "disturbance", detail::disturbanceSettings(), s.disturbance);
  const PathConfig& p = s.path;
  y << "path:\n  frame: " << toString(p.frame) << "\n  type: " << toString(p.type) << "\n"
    << "  corner_radius: " << num(p.corner_radius) << "  # m\n";
  if (p.type == PathType::kPolyline) {
    y << "  points:  # m\n";
    for (const auto& pt : p.points) y << "    - " << vec(pt) << "\n";
  } else if (p.type == PathType::kCsv) {
    const std::string file = p.file_resolved.empty() ? p.file : p.file_resolved;
    std::error_code ec;
    const std::string abs = std::filesystem::absolute(file, ec).string();
    y << "  file: " << quotedYaml(ec ? file : abs) << "\n";
  } else {
    y << "  entry_depth: " << num(p.helix.entry_depth) << "  # m\n  radius: " << num(p.helix.radius) << "  # m\n";
    if (p.type == PathType::kHelix) y << "  pitch: " << num(p.helix.pitch) << "  # m per turn\n";
    y << "  turns: " << num(p.helix.turns) << "\n  points_per_turn: " << p.helix.points_per_turn << "\n";
  }
  detail::writeSettings(y, "expect", detail::expectSettings(), s.expect);
  return y.str();
}

}  // namespace rcmsim::scenario
