// `rcmsim info` and `rcmsim export-mjcf`: the arm a scenario runs, and its generated world.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/scenario/settings_table.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/arm_check.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_loader.hpp"
#include "rcmsim/sim/world_summary.hpp"

namespace rcmsim::app {
namespace {

std::string fmt(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string vec3(const Eigen::Vector3d& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]"; }

std::string joints(const control::JointVector& q) {
  std::string s = "[";
  for (int i = 0; i < q.size(); ++i) s += (i ? ", " : "") + fmt(q[i]);
  return s + "]";
}

std::string describeRobot(const scenario::Scenario& s, const run::RobotSetup& r) {
  const description::RobotDescription& d = r.description;
  std::ostringstream os;
  os << "robot: " << d.name << " (" << r.urdf_path << ")\n";
  os << "chain: " << d.base_link << " -> " << d.tip_link << ", " << d.dof() << " moving joints\n";
  os << "  #  joint                    type        lower rad   upper rad   velocity rad/s  effort N m  "
        "accel rad/s^2  jerk rad/s^3  kv N m s/rad\n";
  for (int i = 0; i < d.dof(); ++i) {
    const control::RevoluteJoint& j = d.arm.joints[i];
    char line[320];
    std::snprintf(line, sizeof line, "  %-2d %-24s %-11s %-11s %-11s %-15s %-11s %-14s %-13s %s\n", i + 1,
                  j.name.c_str(), j.continuous ? "continuous" : "revolute", fmt(j.q_min).c_str(),
                  fmt(j.q_max).c_str(), fmt(j.qd_max).c_str(), fmt(d.dynamics[i].effort).c_str(),
                  fmt(r.acceleration_limits[i]).c_str(), fmt(r.jerk_limits[i]).c_str(),
                  fmt(r.mjcf.kv[i]).c_str());
    os << line;
  }
  os << "limits: velocity from the URDF; acceleration and jerk "
     << (s.robot.acceleration_limits.size() ? "given" : "derived (velocity / 0.2 s, acceleration / 0.01 s)")
     << "\n";
  os << "base pose: xyz " << vec3(s.robot.base_pose.xyz) << " m, rpy " << vec3(s.robot.base_pose.rpy) << " rad\n";
  os << "tip link: " << d.tip_link << "; tool mount in it: xyz " << vec3(s.tool.mount.xyz) << " m, rpy "
     << vec3(s.tool.mount.rpy) << " rad; tool " << fmt(s.tool.length) << " m along the mount's +z\n";
  os << "reach: " << fmt(scenario::armReachBound(r.arm, s.tool.length))
     << " m from the shoulder " << vec3(scenario::armShoulderWorld(r.arm))
     << " m (upper bound: arm offsets + tool); trocar at "
     << fmt((s.trocar.position - scenario::armShoulderWorld(r.arm)).norm()) << " m\n";
  os << "initial q: " << joints(r.initial_q) << " rad";
  if (r.initial_q_auto) {
    os << " (auto: tip " << fmt(1e3 * r.auto_result.standoff) << " mm above the incision, limit clearance "
       << fmt(100.0 * r.auto_result.limit_clearance) << " % of a range, sigma_min "
       << fmt(r.auto_result.sigma_min) << ")";
  }
  os << "\n";
  double mass = d.base.inertial.mass;
  for (const auto& b : d.bodies) mass += b.inertial.mass;
  os << "mass: " << fmt(mass) << " kg in the URDF; servo bandwidth " << fmt(r.mjcf.servo_bandwidth) << " rad/s\n";
  // each warning names its file and says "warning:" itself ("<urdf>: warning: ...")
  for (const std::string& w : r.warnings) os << w << "\n";
  return os.str();
}

}  // namespace

int infoCommand(const Args& raw) {
  ParsedArgs a;
  try {
    a = parseCommandArgs("info", raw);
    if (a.positional.size() > 1) throw UsageError("info takes at most one SCENARIO file");
    if (a.has("--settings") && !a.positional.empty()) {
      throw UsageError("info --settings takes no SCENARIO file");
    }
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  if (a.has("--settings")) {
    // the settings declared in the table: key, unit, default, range and meaning
    for (const std::string& section : scenario::settingsSections()) {
      std::printf("### `%s`\n\n%s\n", section.c_str(), scenario::settingsMarkdown(section).c_str());
    }
    return 0;
  }
  try {
    const std::string dir = a.value("--model-dir").empty() ? run::findModelDir() : a.value("--model-dir");
    if (a.positional.empty()) {
      // the default world: the shipped Panda in default.yaml's place
      const scenario::Scenario s = scenario::loadScenarioFromString(
          "name: info\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n", "(defaults)");
      const run::RobotSetup r = run::setupRobot(s, dir);
      auto model = run::loadScenarioWorld(dir + "/world.xml.in", s, r);
      std::fputs(sim::describeWorld(model.get(), run::worldConfigFor(s, r)).c_str(), stdout);
      return 0;
    }
    const scenario::Scenario s = loadScenarioArgs(a.positional[0], a.all("--param"));
    const run::RobotSetup r = run::setupRobot(s, dir);
    std::fputs(describeRobot(s, r).c_str(), stdout);
    if (a.has("--world")) {
      auto model = run::loadScenarioWorld(dir + "/world.xml.in", s, r);
      std::fputs(sim::describeWorld(model.get(), run::worldConfigFor(s, r)).c_str(), stdout);
    }
    return 0;
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
}

int exportMjcfCommand(const Args& raw) {
  ParsedArgs a;
  try {
    a = parseCommandArgs("export-mjcf", raw);
    if (a.positional.size() != 1) throw UsageError("export-mjcf needs exactly one SCENARIO file");
    if (a.value("--out").empty()) throw UsageError("export-mjcf needs --out FILE.xml");
    (void)checkOutputFile(a.value("--out"), "--out");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  } catch (const std::runtime_error& e) {  // the output's folder: bad input
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  try {
    const std::string dir = a.value("--model-dir").empty() ? run::findModelDir() : a.value("--model-dir");
    const scenario::Scenario s = loadScenarioArgs(a.positional[0], a.all("--param"));
    run::RobotSetup r = run::setupRobot(s, dir);
    run::useCollisionGeoms(r);  // the run's model, with the URDF's collision geometry (group 3)
    const std::string template_path = dir + "/world.xml.in";
    const std::string xml =
        sim::generateWorldXml(sim::readTextFile(template_path), template_path, run::worldConfigFor(s, r));
    // it must compile as written (MuJoCo's own loader, meshes by absolute path)
    std::string warning;
    sim::loadModelFromString(xml, a.value("--out"), &warning);
    run::writeFileAtomically(a.value("--out"), xml);
    for (const std::string& w : r.warnings) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
    if (!warning.empty()) std::fprintf(stderr, "rcmsim: %s\n", warning.c_str());
    std::printf("%s: the world of %s (%s, %d joints, tip link %s)\n", a.value("--out").c_str(),
                a.positional[0].c_str(), r.description.name.c_str(), r.description.dof(),
                r.description.tip_link.c_str());
    return 0;
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
}

}  // namespace rcmsim::app
