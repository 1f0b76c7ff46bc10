#include "rcmsim/description/arm_mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/io/mjcf_number.hpp"

namespace rcmsim::description {
namespace {

// a body the URDF leaves without mass gets this much, so that MuJoCo accepts it (it needs a
// positive mass and inertia on every moving body); small against any real link
constexpr double kStandInMass = 0.01;        // kg
constexpr double kStandInInertia = 1e-5;     // kg m^2
constexpr double kMinPrincipalInertia = 1e-8;  // kg m^2

std::string num(double v) { return io::mjcfNumber(v); }
std::string vec(const Eigen::Vector3d& v) { return io::mjcfVector(v); }

std::string poseAttrs(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return "pos=\"" + vec(X.translation()) + "\" quat=\"" + num(q.w()) + " " + num(q.x()) + " " +
         num(q.y()) + " " + num(q.z()) + "\"";
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string mjName(const std::string& urdf_name) {
  return xmlEscape(isReservedWorldName(urdf_name) ? "urdf_" + urdf_name : urdf_name);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// why MuJoCo 2.2.2 cannot load the mesh at `path`, or empty when it can
std::string meshProblem(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string ext = lower(fs::path(path).extension().string());
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be read";
  if (ext == ".stl") {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    char header[84] = {};
    in.read(header, 84);
    if (ec || size < 84 || !in) return "is not a binary STL (MuJoCo 2.2.2 reads binary STL only)";
    std::uint32_t n = 0;
    for (int i = 0; i < 4; ++i) n |= static_cast<std::uint32_t>(static_cast<unsigned char>(header[80 + i])) << (8 * i);
    if (size != 84 + 50ull * n) {
      return std::string(header, 5) == "solid" ? "is an ASCII STL (MuJoCo 2.2.2 reads binary STL only)"
                                               : "is not a valid binary STL (size does not match its triangle count)";
    }
    if (n < 4) return "has fewer than 4 triangles";
    return {};
  }
  if (ext == ".obj") {
    int vertices = 0, faces = 0;
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("v ", 0) == 0) ++vertices;
      if (line.rfind("f ", 0) == 0) ++faces;
    }
    if (vertices < 4 || faces < 1) return "is an OBJ without a solid (fewer than 4 vertices or no face)";
    return {};
  }
  return "is a " + (ext.empty() ? std::string("file without extension") : ext + " file") +
         " (MuJoCo 2.2.2 reads STL and OBJ meshes only)";
}

// the principal inertias of I, raised where needed so that MuJoCo accepts them (positive, and
// each at most the sum of the other two, in floating point: MuJoCo 2.2.2 checks A + B >= C
// without a tolerance), with the principal axes (columns of V) and the tensor they make
struct Principal {
  Eigen::Vector3d l;  ///< ascending
  Eigen::Matrix3d V;  ///< a rotation: right-handed columns
  Eigen::Matrix3d I;  ///< V diag(l) V^T
  bool changed{false};
};

Principal regularised(const Eigen::Matrix3d& I) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (I + I.transpose()));
  Principal p;
  p.l = eig.eigenvalues();
  p.V = eig.eigenvectors();
  if (p.V.determinant() < 0.0) p.V.col(2) *= -1.0;
  const Eigen::Vector3d l0 = p.l;
  for (int i = 0; i < 3; ++i) p.l[i] = std::max(p.l[i], kMinPrincipalInertia);
  // sorted ascending: l2 <= l0 + l1 is the only inequality that can fail
  if (p.l[2] > p.l[0] + p.l[1]) p.l[1] = p.l[2] - p.l[0];
  while (p.l[0] + p.l[1] < p.l[2]) p.l[1] = std::nextafter(p.l[1], INFINITY);  // round-off
  p.changed = (p.l - l0).norm() > 1e-12 * std::max(1.0, l0.cwiseAbs().maxCoeff());
  p.I = eig.eigenvectors() * p.l.asDiagonal() * eig.eigenvectors().transpose();
  return p;
}

struct Emitter {
  const RobotDescription& d;
  const ArmMjcfOptions& opt;
  ArmMjcf& out;
  std::map<std::string, std::string> meshes;  // key (path + scale) -> asset name
  std::ostringstream assets;

  // the offset along which a stand-in capsule lies: to the next body's origin
  Eigen::Vector3d childOffset(int body) const {
    if (body < 0) return d.arm.joints[0].X_PJ.translation();
    if (body + 1 < d.arm.dof) return d.arm.joints[body + 1].X_PJ.translation();
    return d.arm.X_LF.translation();
  }

  void standIn(std::ostream& os, int body, const std::string& indent) {
    const Eigen::Vector3d to = childOffset(body);
    const double len = to.norm();
    if (len < 0.02) {
      os << indent << "<geom class=\"rcmsim_arm_visual\" type=\"sphere\" size=\"0.03\"/>\n";
      return;
    }
    const double r = std::clamp(0.1 * len, 0.015, 0.05);
    os << indent << "<geom class=\"rcmsim_arm_visual\" type=\"capsule\" fromto=\"0 0 0 " << vec(to)
       << "\" size=\"" << num(r) << "\"/>\n";
  }

  void geom(std::ostream& os, const LinkGeom& g, int body, const std::string& indent,
            bool& stood_in) {
    const std::string cls = g.collision ? "rcmsim_arm_collision" : "rcmsim_arm_visual";
    const std::string pose = poseAttrs(g.X_BG);
    switch (g.type) {
      case LinkGeom::Type::Box:
        os << indent << "<geom class=\"" << cls << "\" type=\"box\" " << pose << " size=\""
           << vec(0.5 * g.size.cwiseMax(1e-6)) << "\"/>\n";
        return;
      case LinkGeom::Type::Cylinder:
        os << indent << "<geom class=\"" << cls << "\" type=\"cylinder\" " << pose << " size=\""
           << num(std::max(g.size[0], 1e-6)) << " " << num(std::max(0.5 * g.size[1], 1e-6)) << "\"/>\n";
        return;
      case LinkGeom::Type::Sphere:
        os << indent << "<geom class=\"" << cls << "\" type=\"sphere\" " << pose << " size=\""
           << num(std::max(g.size[0], 1e-6)) << "\"/>\n";
        return;
      case LinkGeom::Type::Mesh: break;
    }
    std::string problem;
    if (opt.meshes_as_stand_ins) {
      problem = "is replaced, with every mesh, because MuJoCo rejected the meshes";
    } else if (g.mesh_path.empty()) {
      problem = "was not found";
    } else {
      problem = meshProblem(g.mesh_path);
    }
    if (!problem.empty()) {
      out.warnings.push_back(d.urdf_path + ": warning: mesh '" + g.mesh_uri + "' of link '" + g.link +
                             "' " + problem + "; a capsule along the link stands in for it");
      // one stand-in per body is enough, and only for what is seen
      if (!g.collision && !stood_in) {
        standIn(os, body, indent);
        stood_in = true;
      }
      return;
    }
    const std::string key = g.mesh_path + "|" + vec(g.mesh_scale);
    auto it = meshes.find(key);
    if (it == meshes.end()) {
      const std::string name = "arm_mesh_" + std::to_string(meshes.size());
      assets << "    <mesh name=\"" << name << "\" file=\"" << xmlEscape(g.mesh_path) << "\" scale=\""
             << vec(g.mesh_scale) << "\"/>\n";
      it = meshes.emplace(key, name).first;
    }
    os << indent << "<geom class=\"" << cls << "\" type=\"mesh\" mesh=\"" << it->second << "\" "
       << pose << "/>\n";
  }

  void inertial(std::ostream& os, const ArmBody& b, bool moving, const std::string& indent) {
    Inertial in = b.inertial;
    if (!(in.mass > 0.0)) {
      if (!moving) return;  // a welded base needs none
      in.mass = kStandInMass;
      in.I_C_B = kStandInInertia * Eigen::Matrix3d::Identity();
    }
    const Principal pr = regularised(in.I_C_B);
    const Eigen::Matrix3d& I = pr.I;
    if (pr.changed && b.inertial.mass > 0.0) {
      out.warnings.push_back(d.urdf_path + ": warning: the inertia of link '" + b.link +
                             "' is not physical (a principal moment <= 0 or above the sum of the "
                             "other two); it was raised to the nearest one MuJoCo accepts");
    }
    os << indent << "<inertial pos=\"" << vec(in.p_BC) << "\" mass=\"" << num(in.mass) << "\" ";
    if (I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0) {
      // already principal: MuJoCo's iteration ends at once, exactly
      os << "fullinertia=\"" << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " 0 0 0\"/>\n";
      return;
    }
    // a full tensor goes in as its principal axes: MuJoCo 2.2.2 diagonalises a fullinertia with
    // a Jacobi iteration that stops at an off-diagonal of 1e-12 kg m^2, which leaves errors of
    // about 1e-9 kg m^2 in the compiled tensor; Eigen's decomposition is exact to round-off
    // (tests/sim/urdf_native_crosscheck_test.cpp), and its moments are the ones just checked
    Eigen::Quaterniond q(pr.V);
    q.normalize();
    if (q.w() < 0.0) q.coeffs() *= -1.0;
    os << "quat=\"" << num(q.w()) << " " << num(q.x()) << " " << num(q.y()) << " " << num(q.z())
       << "\" diaginertia=\"" << vec(pr.l) << "\"/>\n";
  }

  void geoms(std::ostream& os, const ArmBody& b, int body, const std::string& indent) {
    bool stood_in = false;
    bool any_visual = false;
    for (const LinkGeom& g : b.geoms) {
      if (g.collision && !opt.collision_geoms) continue;
      geom(os, g, body, indent, stood_in);
      any_visual = any_visual || !g.collision;
    }
    // a moving body without any visual: a capsule, so that the arm is seen
    if (!any_visual && body >= 0) standIn(os, body, indent);
  }
};

}  // namespace

bool isReservedWorldName(const std::string& name) {
  static const char* const kReserved[] = {"world", "floor", "tool", "tissue", "trocar", "trocar_cannula",
                                          "trocar_x", "trocar_y", "trocar_z", "trocar_tilt_x",
                                          "trocar_tilt_y"};
  for (const char* r : kReserved) {
    if (name == r) return true;
  }
  return false;
}

std::vector<double> jointInertiaDiagonal(const RobotDescription& d, const control::JointVector& q) {
  control::KinematicsData kin;
  control::forwardKinematics(d.arm, q, kin);
  std::vector<double> M(d.arm.dof, 0.0);
  for (int i = 0; i < d.arm.dof; ++i) {
    const Eigen::Vector3d a = kin.X_WJ[i].linear() * d.arm.joints[i].axis_J;
    const Eigen::Vector3d o = kin.X_WJ[i].translation();
    for (int k = i; k < d.arm.dof; ++k) {
      const Inertial& in = d.bodies[k].inertial;
      const Eigen::Matrix3d R = kin.X_WJ[k].linear();
      const Eigen::Vector3d c = kin.X_WJ[k] * in.p_BC;
      M[i] += in.mass * a.cross(c - o).squaredNorm() + a.dot(R * in.I_C_B * R.transpose() * a);
    }
  }
  return M;
}

ArmMjcf generateArmMjcf(const RobotDescription& d, const ArmMjcfOptions& opt) {
  const int n = d.arm.dof;
  if (static_cast<int>(d.bodies.size()) != n || static_cast<int>(d.dynamics.size()) != n) {
    throw std::invalid_argument("arm MJCF: the description's bodies do not match its joints");
  }
  if (opt.q_servo.size() != n || !opt.q_servo.allFinite()) {
    throw std::invalid_argument("arm MJCF: q_servo needs " + std::to_string(n) + " finite joint angles");
  }
  if (opt.extra_friction.size() != 0 && opt.extra_friction.size() != n) {
    throw std::invalid_argument("arm MJCF: extra_friction needs " + std::to_string(n) + " entries");
  }
  if (!(opt.servo_bandwidth > 0.0) || !std::isfinite(opt.servo_bandwidth) || !(opt.armature >= 0.0)) {
    throw std::invalid_argument("arm MJCF: servo_bandwidth must be > 0 rad/s and armature >= 0 kg m^2");
  }
  ArmMjcf out;
  out.dof = n;
  out.servo_bandwidth = opt.servo_bandwidth;
  Emitter e{d, opt, out, {}, {}};

  // servo gains: one bandwidth for every joint, kv = bandwidth * (M_ii + armature)
  const std::vector<double> M = jointInertiaDiagonal(d, opt.q_servo);
  for (int i = 0; i < n; ++i) {
    out.joint_inertia.push_back(M[i] + opt.armature);
    out.kv.push_back(opt.servo_bandwidth * out.joint_inertia.back());
    out.joint_names.push_back(mjName(d.arm.joints[i].name));
  }

  std::ostringstream os;
  os << "    <!-- generated from " << xmlEscape(d.urdf_path) << " (robot '" << xmlEscape(d.name)
     << "'), base link '" << xmlEscape(d.base_link) << "', tip link '" << xmlEscape(d.tip_link)
     << "' -->\n";
  os << "    <body name=\"" << mjName(d.base.link) << "\" " << poseAttrs(opt.X_WB) << ">\n";
  e.inertial(os, d.base, false, "      ");
  e.geoms(os, d.base, -1, "      ");
  std::string indent = "      ";
  for (int i = 0; i < n; ++i) {
    const control::RevoluteJoint& j = d.arm.joints[i];
    const JointDynamics& dyn = d.dynamics[i];
    os << indent << "<body name=\"" << mjName(d.bodies[i].link) << "\" " << poseAttrs(j.X_PJ) << ">\n";
    const std::string in = indent + "  ";
    e.inertial(os, d.bodies[i], true, in);
    const double friction = dyn.friction + (opt.extra_friction.size() ? opt.extra_friction[i] : 0.0);
    os << in << "<joint name=\"" << out.joint_names[i] << "\" type=\"hinge\" axis=\"" << vec(j.axis_J)
       << "\" ";
    if (j.limited()) {
      os << "limited=\"true\" range=\"" << num(j.q_min) << " " << num(j.q_max) << "\" ";
    } else {
      os << "limited=\"false\" ";
    }
    os << "damping=\"" << num(dyn.damping) << "\" frictionloss=\"" << num(friction) << "\" armature=\""
       << num(opt.armature) << "\"/>\n";
    e.geoms(os, d.bodies[i], i, in);
    indent = in;
  }
  // the tool at the mount: X_LF (tip link in the last joint frame) then the mount
  os << indent << "  <body name=\"tool\" " << poseAttrs(d.arm.X_LF * opt.X_TM) << ">\n"
     << "${tool_body}" << indent << "  </body>\n";
  for (int i = n - 1; i >= 0; --i) {
    indent.resize(indent.size() - 2);
    os << indent << "</body>\n";
  }
  os << "    </body>\n";
  out.bodies = os.str();
  out.assets = e.assets.str();

  std::ostringstream act;
  for (int i = 0; i < n; ++i) {
    const control::RevoluteJoint& j = d.arm.joints[i];
    act << "    <velocity name=\"act" << i + 1 << "\" joint=\"" << out.joint_names[i] << "\" kv=\""
        << num(out.kv[i]) << "\" ctrllimited=\"true\" ctrlrange=\"" << num(-j.qd_max) << " "
        << num(j.qd_max) << "\"";
    if (d.dynamics[i].effort > 0.0) {
      act << " forcelimited=\"true\" forcerange=\"" << num(-d.dynamics[i].effort) << " "
          << num(d.dynamics[i].effort) << "\"";
    }
    act << "/>\n";
  }
  out.actuators = act.str();
  return out;
}

}  // namespace rcmsim::description
