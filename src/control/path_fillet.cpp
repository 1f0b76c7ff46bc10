#include "rcmsim/control/path_fillet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rcmsim::control {
namespace {

void push(std::vector<Eigen::Vector3d>& out, const Eigen::Vector3d& p) {
  if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
}

}  // namespace

std::vector<Eigen::Vector3d> filletCorners(const std::vector<Eigen::Vector3d>& points, double radius,
                                           double max_step_angle) {
  if (!std::isfinite(radius) || radius < 0.0) {
    throw std::invalid_argument("path corner radius must be a finite value >= 0 m");
  }
  if (!std::isfinite(max_step_angle) || !(max_step_angle > 0.0)) {
    throw std::invalid_argument("path fillet step angle must be > 0 rad");
  }
  if (radius == 0.0 || points.size() < 3) return points;

  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size() * 4);
  push(out, points.front());
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d& P = points[i];
    const Eigen::Vector3d s1 = P - points[i - 1];
    const Eigen::Vector3d s2 = points[i + 1] - P;
    const double l1 = s1.norm(), l2 = s2.norm();
    if (!(l1 > 0.0) || !(l2 > 0.0)) {
      push(out, P);
      continue;
    }
    const Eigen::Vector3d u1 = s1 / l1, u2 = s2 / l2;
    const double theta = std::acos(std::clamp(u1.dot(u2), -1.0, 1.0));  // turning angle
    if (theta < 1e-9) {
      push(out, P);
      continue;
    }
    // tangent length, capped at half of each segment (so neighbouring arcs never overlap)
    const double half = std::tan(0.5 * theta);
    const double t = std::min({radius * half, 0.5 * l1, 0.5 * l2});
    const double r = t / half;
    // the arc starts at A on the incoming segment and turns in the plane of u1 and n
    const Eigen::Vector3d A = P - t * u1;
    Eigen::Vector3d n = u2 - u1.dot(u2) * u1;
    if (n.norm() < 1e-12) {  // a full reversal: no plane, keep the sharp vertex
      push(out, P);
      continue;
    }
    n.normalize();
    const Eigen::Vector3d C = A + r * n;
    const int m = std::max(2, static_cast<int>(std::ceil(theta / max_step_angle)));
    for (int k = 0; k <= m; ++k) {
      const double phi = theta * k / m;
      push(out, C - r * std::cos(phi) * n + r * std::sin(phi) * u1);
    }
  }
  push(out, points.back());
  return out;
}

}  // namespace rcmsim::control
