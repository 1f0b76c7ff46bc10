#include "rcmsim/control/patient_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rcmsim::control {
namespace {

// the closest point of an axis-aligned ellipsoid (N = 2 or 3) with semi-axes e to y: x_i =
// e_i^2 y_i / (t + e_i^2) with t the root of F(t) = sum (e_i y_i / (t + e_i^2))^2 - 1, which is
// convex and decreasing on t > -min e_i^2: t > 0 outside, t < 0 inside. Newton's method inside a
// bisection bracket.
template <int N>
double closestOnEllipsoid(const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, 1>& y,
                          Eigen::Matrix<double, N, 1>& x) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const Vec s = y.cwiseAbs();
  const Vec e2 = e.cwiseProduct(e);
  const double f0 = s.cwiseQuotient(e).squaredNorm();
  if (f0 == 1.0) {
    x = y;
    return 0.0;
  }
  const bool inside = f0 < 1.0;
  int k_min = 0;
  for (int i = 1; i < N; ++i) {
    if (e2[i] < e2[k_min]) k_min = i;
  }
  auto F = [&](double t, double& dF) {
    double f = -1.0;
    dF = 0.0;
    for (int i = 0; i < N; ++i) {
      const double r = e[i] * s[i] / (t + e2[i]);
      f += r * r;
      dF += -2.0 * r * r / (t + e2[i]);
    }
    return f;
  };
  double lo, hi;
  if (inside) {
    lo = -e2[k_min];
    hi = 0.0;
    // on the smallest axis with no component along it the root may not exist in the bracket:
    // the nearest surface point is then straight along that axis
    double dF = 0.0;
    if (s[k_min] <= 1e-15 * e[k_min] && F(lo * (1.0 - 1e-12), dF) < 0.0) {
      Vec c = s;
      double rest = 0.0;
      for (int i = 0; i < N; ++i) {
        if (i == k_min) continue;
        c[i] = e2[i] * s[i] / (e2[i] - e2[k_min]);
        rest += (c[i] / e[i]) * (c[i] / e[i]);
      }
      if (rest <= 1.0) {
        c[k_min] = e[k_min] * std::sqrt(1.0 - rest);
        for (int i = 0; i < N; ++i) x[i] = std::copysign(c[i], y[i] == 0.0 && i == k_min ? 1.0 : y[i]);
        return -(x - y).norm();
      }
    }
  } else {
    lo = 0.0;
    hi = std::sqrt(static_cast<double>(N)) * e.cwiseProduct(s).maxCoeff();
  }
  double t = inside ? hi : lo;
  for (int it = 0; it < 100; ++it) {
    double dF = 0.0;
    const double f = F(t, dF);
    if (f > 0.0) lo = t; else hi = t;
    if (std::abs(f) < 1e-15 || hi - lo <= 1e-16 * std::max(1.0, std::abs(t))) break;
    double tn = dF < 0.0 ? t - f / dF : 0.5 * (lo + hi);
    if (!(tn > lo && tn < hi)) tn = 0.5 * (lo + hi);
    t = tn;
  }
  for (int i = 0; i < N; ++i) x[i] = std::copysign(e2[i] * s[i] / (t + e2[i]), y[i]);
  const double d = (x - y).norm();
  return inside ? -d : d;
}

void requirePositive(const Eigen::VectorXd& v, const char* field) {
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || !(v[i] > 0.0)) {
      throw std::invalid_argument(std::string(field) + ": each component must be finite and > 0 m");
    }
  }
}

}  // namespace

const char* toString(PatientBody body) {
  switch (body) {
    case PatientBody::kTable: return "table";
    case PatientBody::kAbdomen: return "abdomen";
    case PatientBody::kNone: break;
  }
  return "none";
}

double pointEllipsoidDistance(const Eigen::Vector3d& e, const Eigen::Vector3d& y, Eigen::Vector3d& x) {
  return closestOnEllipsoid<3>(e, y, x);
}

double pointEllipseDistance(const Eigen::Vector2d& e, const Eigen::Vector2d& y, Eigen::Vector2d& x) {
  return closestOnEllipsoid<2>(e, y, x);
}

void PatientGeometry::validate() const {
  requirePositive(table_size, "patient.table.size");
  requirePositive(abdomen_semi_axes, "patient.abdomen.size");
  if (!table_offset_P.allFinite()) throw std::invalid_argument("patient.table.offset: must be finite");
  if (!X_WP.matrix().allFinite()) throw std::invalid_argument("patient.pose: must be finite");
}

Eigen::Vector3d PatientGeometry::tableCentreP() const {
  return Eigen::Vector3d(table_offset_P.x(), table_offset_P.y(), -0.5 * table_size.z());
}

namespace {

ObstacleDistance toWorld(const Eigen::Isometry3d& X_WP, ObstacleDistance d) {
  d.p_W_closest = X_WP * d.p_W_closest;
  d.n_W = X_WP.linear() * d.n_W;
  return d;
}

}  // namespace

ObstacleDistance PatientGeometry::tableDistance(const Eigen::Vector3d& p_W) const {
  return toWorld(X_WP, tableDistanceP(X_WP.inverse() * p_W));
}

ObstacleDistance PatientGeometry::abdomenDistance(const Eigen::Vector3d& p_W) const {
  return toWorld(X_WP, abdomenDistanceP(X_WP.inverse() * p_W));
}

ObstacleDistance PatientGeometry::tableDistanceP(const Eigen::Vector3d& p_P) const {
  // signed distance to a box: outside, the clamped point; inside, the nearest face
  const Eigen::Vector3d c = tableCentreP();
  const Eigen::Vector3d h = tableHalfSize();
  const Eigen::Vector3d p = p_P - c;
  ObstacleDistance out;
  out.body = PatientBody::kTable;
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  Eigen::Vector3d closest;
  Eigen::Vector3d n;
  if ((q.array() > 0.0).any()) {
    closest = p.cwiseMax(-h).cwiseMin(h);
    const Eigen::Vector3d d = p - closest;
    out.distance_m = d.norm();
    n = d / out.distance_m;
  } else {
    int k = 0;
    for (int i = 1; i < 3; ++i) {
      if (q[i] > q[k]) k = i;
    }
    out.distance_m = q[k];
    closest = p;
    closest[k] = std::copysign(h[k], p[k]);
    n = Eigen::Vector3d::Zero();
    n[k] = p[k] >= 0.0 ? 1.0 : -1.0;
  }
  out.p_W_closest = closest + c;
  out.n_W = n;
  return out;
}

ObstacleDistance PatientGeometry::abdomenDistanceP(const Eigen::Vector3d& p_P) const {
  // the upper half of the ellipsoid (z >= 0 of P): above the table top the nearest point of the
  // whole ellipsoid is on that half (an axis-aligned ellipsoid's nearest point has the query's
  // signs); below it, the nearest point is on the base (the ellipse in z = 0) or its rim
  const Eigen::Vector3d& p = p_P;
  const Eigen::Vector3d& e = abdomen_semi_axes;
  ObstacleDistance out;
  out.body = PatientBody::kAbdomen;
  Eigen::Vector3d closest;
  if (p.z() >= 0.0) {
    out.distance_m = pointEllipsoidDistance(e, p, closest);
    if (out.distance_m < 0.0 && p.z() < -out.distance_m) {
      // inside, nearer the base than the dome
      out.distance_m = -p.z();
      closest = Eigen::Vector3d(p.x(), p.y(), 0.0);
    }
  } else {
    const Eigen::Vector2d xy = p.head<2>();
    Eigen::Vector2d rim;
    const double d2 = pointEllipseDistance(e.head<2>(), xy, rim);
    if (d2 <= 0.0) {
      closest = Eigen::Vector3d(p.x(), p.y(), 0.0);
    } else {
      closest = Eigen::Vector3d(rim.x(), rim.y(), 0.0);
    }
    out.distance_m = (p - closest).norm();
  }
  Eigen::Vector3d n = p - closest;
  const double len = n.norm();
  if (len > 1e-12) {
    n /= len;
    if (out.distance_m < 0.0) n = -n;
  } else {
    // on the surface: the ellipsoid's gradient
    n = closest.cwiseQuotient(e.cwiseProduct(e));
    n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
  }
  out.p_W_closest = closest;
  out.n_W = n;
  return out;
}

ObstacleDistance PatientGeometry::distance(const Eigen::Vector3d& p_W) const {
  const ObstacleDistance t = tableDistance(p_W);
  const ObstacleDistance a = abdomenDistance(p_W);
  return a.distance_m < t.distance_m ? a : t;
}

bool PatientGeometry::surfacePoint(const Eigen::Vector2d& xy_P, Eigen::Vector3d& p_W,
                                   Eigen::Vector3d& n_W) const {
  const Eigen::Vector3d& e = abdomen_semi_axes;
  const double r = (xy_P.x() / e.x()) * (xy_P.x() / e.x()) + (xy_P.y() / e.y()) * (xy_P.y() / e.y());
  if (!(r < 1.0)) return false;
  const Eigen::Vector3d p(xy_P.x(), xy_P.y(), e.z() * std::sqrt(1.0 - r));
  p_W = X_WP * p;
  n_W = (X_WP.linear() * p.cwiseQuotient(e.cwiseProduct(e))).normalized();
  return true;
}

bool PatientGeometry::insideAbdomen(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p = X_WP.inverse() * p_W;
  return p.z() > 0.0 && p.cwiseQuotient(abdomen_semi_axes).squaredNorm() < 1.0;
}

}  // namespace rcmsim::control
