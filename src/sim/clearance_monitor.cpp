#include "rcmsim/sim/clearance_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

constexpr double kStep = 0.005;  // m, spacing of the points along an edge or an axis

// n + 1 points from a to b, at most kStep apart
void addSegment(std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kStep)));
  for (int i = 0; i <= n; ++i) pts.push_back(a + (b - a) * (static_cast<double>(i) / n));
}

Eigen::Isometry3d geomPose(const mjData* d, int g) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = d->geom_xmat[9 * g + 3 * r + c];
    X.translation()[r] = d->geom_xpos[3 * g + r];
  }
  return X;
}

}  // namespace

ClearanceMonitor::ClearanceMonitor(const mjModel* m, const WorldLayout& layout,
                                   const control::PatientGeometry& patient, double port_exclusion_m)
    : m_(m), layout_(layout), patient_(patient), port_exclusion_m_(port_exclusion_m), d_(makeData(m)) {
  patient_.validate();
  if (!(port_exclusion_m_ >= 0.0) || !std::isfinite(port_exclusion_m_)) {
    throw std::invalid_argument("clearance: port exclusion must be >= 0 m");
  }
  // the parts: the welded base, each moving body, the flange and the tool
  std::vector<int> bodies;
  const int first = m->jnt_bodyid[layout.arm_joint[0]];
  bodies.push_back(m->body_parentid[first]);
  for (int i = 0; i < layout.dof; ++i) bodies.push_back(m->jnt_bodyid[layout.arm_joint[i]]);
  for (std::size_t p = 0; p < bodies.size(); ++p) {
    const char* name = mj_id2name(m, mjOBJ_BODY, bodies[p]);
    part_names_.push_back(name ? name : "body" + std::to_string(bodies[p]));
    part_moved_by_.push_back(static_cast<int>(p));
    // the collision geometry, or the visual where there is none
    bool any_collision = false;
    for (int g = 0; g < m->ngeom; ++g) {
      any_collision = any_collision || (m->geom_bodyid[g] == bodies[p] && m->geom_group[g] == 3);
    }
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != bodies[p]) continue;
      if ((m->geom_group[g] == 3) == any_collision) addGeom(g, static_cast<int>(p));
    }
  }
  const int flange = mj_name2id(m, mjOBJ_GEOM, "flange_disc");
  part_names_.push_back("flange");
  part_moved_by_.push_back(layout.dof);
  if (flange >= 0) addGeom(flange, static_cast<int>(part_names_.size()) - 1);
  part_names_.push_back("tool");
  part_moved_by_.push_back(layout.dof);
  addGeom(layout.tool_geom, static_cast<int>(part_names_.size()) - 1);
  sets_.back().shaft = true;
  sets_.back().half_length = m->geom_size[3 * layout.tool_geom + 1];
  sets_.back().p_G.reserve(sets_.back().p_G.size() + 1);
  order_.reserve(sets_.size());
  part_min_.resize(part_names_.size());
}

void ClearanceMonitor::resetPartMinima() {
  for (PartMinimum& p : part_min_) p = PartMinimum{};
}

void ClearanceMonitor::addGeom(int g, int part) {
  PointSet s;
  s.part = part;
  s.geom = g;
  const mjtNum* size = m_->geom_size + 3 * g;
  switch (m_->geom_type[g]) {
    case mjGEOM_MESH: {
      const int mesh = m_->geom_dataid[g];
      const float* v = m_->mesh_vert + 3 * m_->mesh_vertadr[mesh];
      for (int i = 0; i < m_->mesh_vertnum[mesh]; ++i) {
        s.p_G.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      }
      break;
    }
    case mjGEOM_CAPSULE:
      s.radius = size[0];
      addSegment(s.p_G, Eigen::Vector3d(0, 0, -size[1]), Eigen::Vector3d(0, 0, size[1]));
      break;
    case mjGEOM_SPHERE:
      s.radius = size[0];
      s.p_G.emplace_back(Eigen::Vector3d::Zero());
      break;
    case mjGEOM_CYLINDER: {
      // the two rims, and the axis (a cylinder's nearest point to a convex body is on a rim or,
      // end-on, on a cap: the rims bound it within their chord's sagitta)
      const int n = std::max(12, static_cast<int>(std::ceil(2.0 * M_PI * size[0] / kStep)));
      for (int k = 0; k < n; ++k) {
        const double th = 2.0 * M_PI * k / n;
        for (double z : {-size[1], size[1]}) {
          s.p_G.emplace_back(size[0] * std::cos(th), size[0] * std::sin(th), z);
        }
      }
      addSegment(s.p_G, Eigen::Vector3d(0, 0, -size[1]), Eigen::Vector3d(0, 0, size[1]));
      break;
    }
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID: {
      // the box's edges (an ellipsoid stands in as its bounding box: conservative)
      const Eigen::Vector3d h(size[0], size[1], size[2]);
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (double sb : {-1.0, 1.0}) {
          for (double sc : {-1.0, 1.0}) {
            Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
            p0[b] = sb * h[b];
            p0[c] = sc * h[c];
            Eigen::Vector3d p1 = p0;
            p0[a] = -h[a];
            p1[a] = h[a];
            addSegment(s.p_G, p0, p1);
          }
        }
      }
      break;
    }
    default:
      return;  // planes and height fields do not belong to an arm
  }
  if (s.p_G.empty()) return;
  // an STL mesh repeats each vertex in every triangle that has it: once is enough
  std::sort(s.p_G.begin(), s.p_G.end(), [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return std::lexicographical_compare(u.data(), u.data() + 3, v.data(), v.data() + 3);
  });
  s.p_G.erase(std::unique(s.p_G.begin(), s.p_G.end()), s.p_G.end());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : s.p_G) c += p;
  s.centre_G = c / static_cast<double>(s.p_G.size());
  for (const auto& p : s.p_G) s.bound = std::max(s.bound, (p - s.centre_G).norm());
  s.bound += s.radius;
  sets_.push_back(std::move(s));
}

void ClearanceMonitor::measure(const control::JointVector& q, const Eigen::Vector3d& p_W_incision,
                               ClearanceMeasurement& out, bool parts, double t_s) {
  mjData* d = d_.get();
  for (int i = 0; i < layout_.dof; ++i) d->qpos[layout_.arm_qpos[i]] = q[i];
  mj_kinematics(m_, d);
  // every set's pose in the patient frame P, and the lower bounds of its distance to the table
  // and to the abdomen from its bounding sphere; the sets nearest first
  const Eigen::Isometry3d X_PW = patient_.X_WP.inverse();
  const Eigen::Vector3d& e = patient_.abdomen_semi_axes;
  const double e_min = e.minCoeff();
  order_.clear();
  for (std::size_t i = 0; i < sets_.size(); ++i) {
    PointSet& s = sets_[i];
    s.X_PG = X_PW * geomPose(d, s.geom);
    const Eigen::Vector3d c_P = s.X_PG * s.centre_G;
    s.lb_table = patient_.tableDistanceP(c_P).distance_m - s.bound;
    s.lb_abdomen = patient_.abdomenDistanceP(c_P).distance_m - s.bound;
    order_.emplace_back(std::min(s.lb_table, s.lb_abdomen), static_cast<int>(i));
  }
  std::sort(order_.begin(), order_.end());
  ClearanceSample& all = out.nearest;
  ClearanceSample& arm = out.nearest_arm;
  all = ClearanceSample{};
  arm = ClearanceSample{};
  all.distance_m = arm.distance_m = std::numeric_limits<double>::infinity();
  int best_all_set = -1, best_arm_set = -1;
  control::ObstacleDistance od_all, od_arm;
  Eigen::Vector3d p_all = Eigen::Vector3d::Zero(), p_arm = Eigen::Vector3d::Zero();
  const Eigen::Vector3d p_P_incision = X_PW * p_W_incision;
  const Eigen::Vector3d p_P_flange =
      X_PW * Eigen::Vector3d(d->site_xpos[3 * layout_.flange_site], d->site_xpos[3 * layout_.flange_site + 1],
                             d->site_xpos[3 * layout_.flange_site + 2]);
  for (const auto& [lb, i] : order_) {
    const PointSet& s = sets_[i];
    // a set that can lower neither minimum is skipped; sorted, so neither can any later one
    // that is not the arm's
    const bool for_arm = !s.shaft;
    PartMinimum& pm = part_min_[static_cast<std::size_t>(s.part)];
    const bool for_part = parts && lb < pm.min_m;
    if (lb >= all.distance_m && (!for_arm || lb >= arm.distance_m) && !for_part) {
      if (lb >= arm.distance_m && !parts) break;
      continue;
    }
    double bound = for_arm ? std::max(all.distance_m, arm.distance_m) : all.distance_m;
    if (for_part) bound = std::max(bound, pm.min_m);
    const bool table = s.lb_table < bound;
    const bool abdomen = s.lb_abdomen < bound;
    // the shaft: only its points on the flange's side, more than port_exclusion_m above the
    // incision along the axis (z of the capsule's frame, whichever way it points)
    const Eigen::Vector3d a_P = s.X_PG.linear().col(2);
    const double s_R = (p_P_incision - s.X_PG.translation()).dot(a_P);
    const double side = (p_P_flange - s.X_PG.translation()).dot(a_P) >= s_R ? 1.0 : -1.0;
    // the shaft's points, and the exact end of its counted part (so that a sample leaving the
    // counted part does not make the distance jump by the sample spacing)
    const double z_end = s_R + side * port_exclusion_m_;
    const bool end_point = s.shaft && std::abs(z_end) <= s.half_length;
    const std::size_t count = s.p_G.size() + (end_point ? 1 : 0);
    for (std::size_t j = 0; j < count; ++j) {
      const Eigen::Vector3d p_G = j < s.p_G.size() ? s.p_G[j] : Eigen::Vector3d(0.0, 0.0, z_end);
      if (s.shaft && j < s.p_G.size() && side * (p_G.z() - s_R) < port_exclusion_m_) continue;
      const Eigen::Vector3d p_P = s.X_PG * p_G;
      control::ObstacleDistance od;
      od.distance_m = std::numeric_limits<double>::infinity();
      if (table) od = patient_.tableDistanceP(p_P);
      // the abdomen only when it may be nearer: its distance is at least e_min (|E^-1 p| - 1)
      if (abdomen && e_min * (p_P.cwiseQuotient(e).norm() - 1.0) < std::min(od.distance_m, bound + s.radius)) {
        const control::ObstacleDistance oa = patient_.abdomenDistanceP(p_P);
        if (oa.distance_m < od.distance_m) od = oa;
      }
      const double dist = od.distance_m - s.radius;
      if (dist < all.distance_m) {
        all.distance_m = dist;
        best_all_set = i;
        od_all = od;
        p_all = p_P;
      }
      if (for_arm && dist < arm.distance_m) {
        arm.distance_m = dist;
        best_arm_set = i;
        od_arm = od;
        p_arm = p_P;
      }
      if (for_part && dist < pm.min_m) {
        pm.min_m = dist;
        pm.body = od.body;
        pm.t_s = t_s;
      }
    }
  }
  // the nearest pairs in the world
  const auto fill = [&](ClearanceSample& c, int set, const control::ObstacleDistance& od,
                        const Eigen::Vector3d& p_P) {
    if (set < 0) return;
    const PointSet& s = sets_[static_cast<std::size_t>(set)];
    c.part = s.part;
    c.body = od.body;
    c.n_W = patient_.X_WP.linear() * od.n_W;
    c.p_W_body = patient_.X_WP * od.p_W_closest;
    c.p_W_part = patient_.X_WP * (p_P - s.radius * od.n_W);
    c.moved_by = part_moved_by_[static_cast<std::size_t>(s.part)];
  };
  fill(all, best_all_set, od_all, p_all);
  fill(arm, best_arm_set, od_arm, p_arm);
  for (ClearanceSample* c : {&all, &arm}) {
    if (c->part < 0) c->distance_m = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace rcmsim::sim
