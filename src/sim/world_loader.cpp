#include "rcmsim/sim/world_loader.hpp"

#include "rcmsim/io/input_file.hpp"
#include "rcmsim/io/mjcf_number.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <locale>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "rcmsim/control/trocar_frame.hpp"

namespace rcmsim::sim {
namespace {

constexpr int kErrorSize = 2000;
constexpr double kPi = 3.14159265358979323846;

// collapses MuJoCo's multi-line messages into one line
std::string oneLine(const char* text) {
  std::string out;
  bool pending_sep = false;
  for (const char* c = text; *c != '\0'; ++c) {
    if (*c == '\n' || *c == '\r') {
      pending_sep = !out.empty();
      continue;
    }
    if (pending_sep) {
      out += out.back() == ':' ? " " : "; ";
      pending_sep = false;
    }
    out += *c;
  }
  // trim trailing blanks
  while (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out.pop_back();
  return out;
}

void throwingErrorHandler(const char* msg) { throw WorldError("MuJoCo error: " + oneLine(msg)); }

void stderrWarningHandler(const char* msg) {
  std::fprintf(stderr, "rcmsim: MuJoCo warning: %s\n", oneLine(msg).c_str());
}

// full-precision, locale-independent number formatting for MJCF attributes
std::string num(double v) { return io::mjcfNumber(v); }
std::string vec(const Eigen::Vector3d& v) { return io::mjcfVector(v); }

// MJCF camera xyaxes for a camera at `pos` looking at `target` (the camera looks along -z)
std::string lookAtXyAxes(const Eigen::Vector3d& pos, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - pos).normalized();
  Eigen::Vector3d x = f.cross(up);
  if (x.norm() < 1e-6) x = f.cross(Eigen::Vector3d::UnitY());
  x.normalize();
  const Eigen::Vector3d y = (-f).cross(x);  // camera frame: z = -forward, y = z x x (up on screen)
  return vec(x) + " " + vec(y);
}

MjModelPtr compileChecked(mjModel* raw, const std::string& source, const char* error,
                          std::string* warning) {
  if (raw == nullptr) {
    const std::string what = oneLine(error);
    throw WorldError(source + ": " +
                     (what.empty() ? std::string("MuJoCo could not load the model") : what));
  }
  MjModelPtr m(raw);
  const std::string w = oneLine(error);
  if (warning != nullptr) {
    *warning = w.empty() ? std::string() : source + ": " + w;
  } else if (!w.empty()) {
    std::fprintf(stderr, "rcmsim: %s: MuJoCo compiler warning: %s\n", source.c_str(), w.c_str());
  }
  return m;
}

std::string ringGeoms(const WorldConfig& cfg) {
  // N tangential capsules whose axes are at distance R_c from the ring axis: the shaft touches
  // the middle of a capsule when its axis is `trocar_clearance` off the trocar centre
  const int n = cfg.trocar_ring_segments;
  const double r_tube = cfg.trocar_ring_tube_radius;
  const double r_c = cfg.tool_radius + cfg.trocar_clearance + r_tube;
  const double half = r_c * std::tan(kPi / n);
  std::ostringstream os;
  for (int k = 0; k < n; ++k) {
    const double th = 2.0 * kPi * k / n;
    const Eigen::Vector3d c(r_c * std::cos(th), r_c * std::sin(th), 0.0);
    const Eigen::Vector3d t(-std::sin(th), std::cos(th), 0.0);
    os << "      <geom name=\"trocar_ring_" << k << "\" type=\"capsule\" fromto=\""
       << vec(c - half * t) << " " << vec(c + half * t) << "\" size=\"" << num(r_tube)
       << "\" material=\"trocar\" contype=\"0\" conaffinity=\"1\" condim=\"3\" friction=\""
       << num(cfg.trocar_friction) << " 0.005 0.0001\" solref=\""
       << num(std::max(0.002, 2.0 * cfg.timestep)) << " 1\" margin=\""
       << num(cfg.trocar_contact_lookahead) << "\" gap=\"" << num(cfg.trocar_contact_lookahead)
       << "\"/>\n";
  }
  return os.str();
}

std::string ringContactPairs(const WorldConfig& cfg) {
  // the contacts MuJoCo's dynamic detection would create for the shaft and each ring capsule,
  // as explicit pairs (the world uses collision="predefined": no broadphase per step). A pair
  // does not mix its geoms' parameters, so it states the mixed values: condim 3, the geoms'
  // common friction as [slide slide spin roll roll], their common solref, and the ring's
  // margin and gap: a shaft this close is a contact in the gap, without force (the plant's
  // lookahead for its contact substeps)
  std::ostringstream os;
  for (int k = 0; k < cfg.trocar_ring_segments; ++k) {
    os << "    <pair geom1=\"tool_shaft\" geom2=\"trocar_ring_" << k << "\" condim=\"3\" friction=\""
       << num(cfg.trocar_friction) << " " << num(cfg.trocar_friction)
       << " 0.005 0.0001 0.0001\" solref=\"" << num(std::max(0.002, 2.0 * cfg.timestep))
       << " 1\" margin=\"" << num(cfg.trocar_contact_lookahead) << "\" gap=\""
       << num(cfg.trocar_contact_lookahead) << "\"/>\n";
  }
  return os.str();
}

// the tool body's content: flange site and disc, the shaft (the only arm geom that collides),
// the tip site; the shaft runs along the tool frame's +z
std::string toolBody(const WorldConfig& cfg, const std::string& indent) {
  const std::string contact = num(std::max(0.002, 2.0 * cfg.timestep));
  std::ostringstream os;
  os << indent << "<site name=\"flange\" pos=\"0 0 0\" size=\"0.005\" rgba=\"0.9 0.2 0.2 1\"/>\n"
     << indent << "<geom name=\"flange_disc\" class=\"visual\" type=\"cylinder\" fromto=\"0 0 -0.017 0 0 0\" "
     << "size=\"0.035\" material=\"flange\" mass=\"0.05\"/>\n"
     << indent << "<geom name=\"tool_shaft\" type=\"capsule\" fromto=\"0 0 0 0 0 " << num(cfg.tool_length)
     << "\" size=\"" << num(cfg.tool_radius) << "\" material=\"tool\" density=\"8000\" contype=\"1\" "
     << "conaffinity=\"0\" condim=\"3\" friction=\"" << num(cfg.trocar_friction)
     << " 0.005 0.0001\" solref=\"" << contact << " 1\"/>\n"
     << indent << "<site name=\"tool_tip\" pos=\"0 0 " << num(cfg.tool_length) << "\" size=\""
     << num(1.3 * cfg.tool_radius) << "\" material=\"marker\"/>\n";
  return os.str();
}

// the arm's body tree with the tool body's content in place of its ${tool_body} line
std::string armBodies(const WorldConfig& cfg) {
  const std::string token = "${tool_body}";
  const std::size_t at = cfg.arm_bodies.find(token);
  if (at == std::string::npos) throw WorldError("arm MJCF: no ${tool_body} in the arm's body tree");
  const std::size_t line = cfg.arm_bodies.rfind('\n', at);
  const std::size_t tool_open = cfg.arm_bodies.rfind("<body", at);
  std::string indent = "  ";
  if (line != std::string::npos && tool_open != std::string::npos && tool_open > line) {
    indent += cfg.arm_bodies.substr(line + 1, tool_open - line - 1);
  }
  std::string out = cfg.arm_bodies;
  out.replace(at, token.size(), toolBody(cfg, indent));
  return out;
}

// the patient's static body: the table box and the abdomen's ellipsoid (its lower half inside
// the table), visual only
std::string patientBodies(const WorldConfig& cfg) {
  if (!cfg.patient) return "";
  const control::PatientGeometry& pg = *cfg.patient;
  const Eigen::Quaterniond q(pg.X_WP.linear());
  std::ostringstream os;
  os << "    <body name=\"patient\" pos=\"" << vec(pg.X_WP.translation()) << "\" quat=\"" << num(q.w())
     << " " << num(q.x()) << " " << num(q.y()) << " " << num(q.z()) << "\">\n"
     << "      <geom name=\"patient_table\" type=\"box\" pos=\"" << vec(pg.tableCentreP()) << "\" size=\""
     << vec(pg.tableHalfSize()) << "\" material=\"table\" contype=\"0\" conaffinity=\"0\"/>\n"
     << "      <geom name=\"patient_abdomen\" type=\"ellipsoid\" pos=\"0 0 0\" size=\""
     << vec(pg.abdomen_semi_axes) << "\" material=\"skin\" contype=\"0\" conaffinity=\"0\"/>\n"
     << "    </body>\n";
  return os.str();
}

// an overview camera that frames every scene point: from the fixed camera's direction, at the
// distance where the points' bounding sphere fills the vertical field of view (45 deg) with a
// margin; the target is the sphere's centre
void framedOverview(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& pos, Eigen::Vector3d& target) {
  Eigen::Vector3d lo = pts.front(), hi = pts.front();
  for (const Eigen::Vector3d& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  target = 0.5 * (lo + hi);
  double r = 0.0;
  for (const Eigen::Vector3d& p : pts) r = std::max(r, (p - target).norm());
  r = std::max(r, 0.2);
  // the sphere's radius over sin(half the field of view), with 10 % to spare (the video's 16:9
  // frame is wider than tall: the vertical angle bounds it)
  const double half_fov = 22.5 * kPi / 180.0;
  const double dist = 1.1 * r / std::sin(half_fov);
  const Eigen::Vector3d dir = Eigen::Vector3d(1.05 - 0.33, -0.85, 0.75 - 0.33).normalized();
  pos = target + dist * dir;
}

std::map<std::string, std::string> placeholderValues(const WorldConfig& cfg) {
  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W);
  const Eigen::Quaterniond q_WR(X_WR.linear());
  const Eigen::Vector3d p_W = cfg.incision_W;
  std::map<std::string, std::string> v;
  v["timestep"] = num(cfg.timestep);
  // contact time constant: as stiff as MuJoCo allows (>= 2 timesteps)
  v["contact_timeconst"] = num(std::max(0.002, 2.0 * cfg.timestep));
  v["tool_length"] = num(cfg.tool_length);
  v["tool_radius"] = num(cfg.tool_radius);
  v["tip_marker_radius"] = num(1.3 * cfg.tool_radius);
  v["trocar_friction"] = num(cfg.trocar_friction);
  v["incision_pos"] = vec(p_W);
  v["trocar_quat"] =
      num(q_WR.w()) + " " + num(q_WR.x()) + " " + num(q_WR.y()) + " " + num(q_WR.z());
  v["tissue_plate_z"] = num(-(cfg.trocar_ring_tube_radius + 0.004));
  v["trocar_mass"] = num(cfg.trocar_mass);
  v["trocar_tilt_stiffness"] = num(cfg.trocar_tilt_stiffness);
  v["trocar_tilt_damping"] = num(cfg.trocar_tilt_damping);
  v["trocar_lateral_stiffness"] = num(cfg.trocar_stiffness);
  v["trocar_lateral_damping"] = num(cfg.trocar_damping);
  v["trocar_normal_stiffness"] = num(cfg.normalStiffness());
  v["trocar_normal_damping"] = num(cfg.normalDamping());
  v["trocar_ring_geoms"] = ringGeoms(cfg);
  v["trocar_contact_pairs"] = ringContactPairs(cfg);
  std::string q;
  for (int i = 0; i < cfg.q_initial.size(); ++i) q += (i ? " " : "") + num(cfg.q_initial[i]);
  v["initial_qpos"] = q;
  v["arm_assets"] = cfg.arm_assets;
  v["arm_bodies"] = armBodies(cfg);
  v["arm_actuators"] = cfg.arm_actuators;
  v["patient_bodies"] = patientBodies(cfg);
  v["tissue_plate_group"] = cfg.patient ? "5" : "0";  // group 5 is not drawn
  // cameras: an overview of arm and trocar, and a close-up of the incision from the side
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d overview_pos(1.05, -0.85, 0.75);
  Eigen::Vector3d overview_target(0.33, 0.0, 0.33);
  if (!cfg.scene_points_W.empty()) framedOverview(cfg.scene_points_W, overview_pos, overview_target);
  v["overview_camera_pos"] = vec(overview_pos);
  v["overview_camera_xyaxes"] = lookAtXyAxes(overview_pos, overview_target, up);
  const Eigen::Vector3d inc_pos = X_WR * Eigen::Vector3d(0.12, -0.2, 0.12);
  const Eigen::Vector3d inc_target = X_WR * Eigen::Vector3d(0.0, 0.0, 0.03);
  v["incision_camera_pos"] = vec(inc_pos);
  v["incision_camera_xyaxes"] = lookAtXyAxes(inc_pos, inc_target, X_WR.linear().col(2));
  return v;
}

int lineOf(const std::string& text, std::size_t pos) {
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_error == nullptr) mju_user_error = throwingErrorHandler;
    if (mju_user_warning == nullptr) mju_user_warning = stderrWarningHandler;
  });
}

std::string readTextFile(const std::string& path) {
  try {
    return io::readInputFile(path);
  } catch (const io::InputFileError& e) {
    throw WorldError(e.what());
  }
}

MjModelPtr loadModelFromFile(const std::string& path, std::string* warning) {
  installMujocoHandlers();
  // MuJoCo reports a missing file too, but checking first gives a clearer message
  readTextFile(path);  // a regular, readable file under the input cap
  char error[kErrorSize] = "";
  mjModel* raw = mj_loadXML(path.c_str(), nullptr, error, kErrorSize);
  return compileChecked(raw, path, error, warning);
}

MjModelPtr loadModelFromString(const std::string& xml, const std::string& source_name,
                               std::string* warning) {
  installMujocoHandlers();
  // one in-memory file; mjVFS holds fixed-size name tables (about 2 MB), so it lives on the heap
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string vfs_name = "rcmsim_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), vfs_name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw WorldError(source_name + ": cannot create the in-memory MuJoCo file");
  }
  const int index = mj_findFileVFS(vfs.get(), vfs_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[kErrorSize] = "";
  mjModel* raw = nullptr;
  try {
    raw = mj_loadXML(vfs_name.c_str(), vfs.get(), error, kErrorSize);
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  return compileChecked(raw, source_name, error, warning);
}

std::string generateWorldXml(const std::string& template_text, const std::string& template_name,
                             const WorldConfig& cfg) {
  cfg.validate();
  const std::map<std::string, std::string> values = placeholderValues(cfg);
  std::string out;
  out.reserve(template_text.size() + 4096);
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = template_text.find("${", pos);
    if (open == std::string::npos) {
      out.append(template_text, pos, std::string::npos);
      break;
    }
    out.append(template_text, pos, open - pos);
    const std::size_t close = template_text.find('}', open + 2);
    if (close == std::string::npos) {
      throw WorldError(template_name + ": unterminated placeholder at line " +
                       std::to_string(lineOf(template_text, open)));
    }
    const std::string key = template_text.substr(open + 2, close - open - 2);
    const auto it = values.find(key);
    if (it == values.end()) {
      throw WorldError(template_name + ": unknown placeholder ${" + key + "} at line " +
                       std::to_string(lineOf(template_text, open)));
    }
    out += it->second;
    pos = close + 1;
  }
  return out;
}

MjModelPtr loadWorld(const std::string& template_path, const WorldConfig& cfg,
                     std::string* warning) {
  const std::string xml = generateWorldXml(readTextFile(template_path), template_path, cfg);
  MjModelPtr m = loadModelFromString(xml, template_path, warning);
  // the initial configuration must respect the joint ranges of the model
  for (int i = 0; i < cfg.q_initial.size(); ++i) {
    const std::string act = "act" + std::to_string(i + 1);
    const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR, act.c_str());
    if (a < 0 || m->actuator_trntype[a] != mjTRN_JOINT) {
      throw WorldError(template_path + ": no joint servo named '" + act + "'");
    }
    const int j = m->actuator_trnid[2 * a];
    const char* jn = mj_id2name(m.get(), mjOBJ_JOINT, j);
    const std::string name = jn ? jn : act;
    const double lo = m->jnt_range[2 * j];
    const double hi = m->jnt_range[2 * j + 1];
    if (m->jnt_limited[j] && !(cfg.q_initial[i] >= lo && cfg.q_initial[i] <= hi)) {
      std::ostringstream os;
      os << "q_initial[" << i << "]: " << cfg.q_initial[i] << " must be in [" << lo << ", " << hi
         << "] rad (range of " << name << ")";
      throw std::invalid_argument(os.str());
    }
  }
  return m;
}

}  // namespace rcmsim::sim
