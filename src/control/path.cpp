#include "rcmsim/control/path.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rcmsim::control {

Path::Path(std::vector<Eigen::Vector3d> points_W, double min_segment_length)
    : points_(std::move(points_W)) {
  // validate: at least two points, finite, no zero-length segment
  if (points_.size() < 2) {
    std::ostringstream os;
    os << "path: expected at least 2 distinct points, got " << points_.size();
    throw std::invalid_argument(os.str());
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      std::ostringstream os;
      os << "path: point " << i << " is not finite";
      throw std::invalid_argument(os.str());
    }
  }
  const std::size_t n_seg = points_.size() - 1;
  tangent_.resize(n_seg);
  seg_len_.resize(n_seg);
  s_.resize(points_.size());
  curvature_.resize(n_seg);
  s_[0] = 0.0;
  for (std::size_t k = 0; k < n_seg; ++k) {
    const Eigen::Vector3d delta = points_[k + 1] - points_[k];
    const double len = delta.norm();
    if (!(len > min_segment_length)) {
      std::ostringstream os;
      os << "path: segment " << k << " (points " << k << " and " << k + 1 << ") has length "
         << len << " m, must be > " << min_segment_length
         << " m (repeated point; a path needs at least 2 distinct consecutive points)";
      throw std::invalid_argument(os.str());
    }
    tangent_[k] = delta / len;
    seg_len_[k] = len;
    s_[k + 1] = s_[k] + len;
  }
  // curvature vectors from the neighbouring tangents, eqs (21)-(25) with C = K_s x dK/ds
  for (std::size_t k = 0; k < n_seg; ++k) {
    const std::size_t km = (k == 0) ? k : k - 1;
    const std::size_t kp = (k + 1 == n_seg) ? k : k + 1;
    if (km == kp) {
      curvature_[k].setZero();
      continue;
    }
    // arc length between the midpoints of the neighbouring segments
    const double two_ds = (s_[kp] + 0.5 * seg_len_[kp]) - (s_[km] + 0.5 * seg_len_[km]);
    const Eigen::Vector3d dK_ds = (tangent_[kp] - tangent_[km]) / two_ds;
    curvature_[k] = tangent_[k].cross(dK_ds);
  }
}

void Path::projectOnSegment(const Eigen::Vector3d& p_W, std::size_t k, PathProjection& out) const {
  // clamp the orthogonal projection to the segment
  const double t = std::clamp((p_W - points_[k]).dot(tangent_[k]), 0.0, seg_len_[k]);
  out.segment = k;
  out.t = t;
  out.s = s_[k] + t;
  out.p_WS = points_[k] + t * tangent_[k];
  out.d_W = p_W - out.p_WS;
  out.distance = out.d_W.norm();
  out.K_s = tangent_[k];
  out.C = curvature_[k];
  out.curvature = curvature_[k].norm();
}

namespace {

// squared distance of p to segment k, without filling a projection
double segmentDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& m, const Eigen::Vector3d& K,
                        double len) {
  const double t = std::clamp((p - m).dot(K), 0.0, len);
  return (p - m - t * K).squaredNorm();
}

}  // namespace

void Path::projectGlobal(const Eigen::Vector3d& p_W, PathProjection& out, std::size_t first) const {
  const std::size_t n_seg = segmentCount();
  first = std::min(first, n_seg - 1);
  std::size_t best = first;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k < n_seg; ++k) {
    const double d2 = segmentDistance2(p_W, points_[k], tangent_[k], seg_len_[k]);
    if (d2 <= best_d2) {  // ties go to the later segment
      best_d2 = d2;
      best = k;
    }
  }
  projectOnSegment(p_W, best, out);
}

double Path::distanceTo(const Eigen::Vector3d& p_W) const {
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < segmentCount(); ++k) {
    best_d2 = std::min(best_d2, segmentDistance2(p_W, points_[k], tangent_[k], seg_len_[k]));
  }
  return std::sqrt(best_d2);
}

void Path::projectWindowed(const Eigen::Vector3d& p_W, PathCursor& cursor, int window,
                           double jump_distance, PathProjection& out, bool advance) const {
  const std::size_t n_seg = segmentCount();
  const std::size_t first = std::min(cursor.segment, n_seg - 1);
  const std::size_t last = std::min(n_seg - 1, first + static_cast<std::size_t>(std::max(window, 0)));
  // search the window ahead of the cursor; ties go to the later segment
  std::size_t best = first;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k <= last; ++k) {
    const double d2 = segmentDistance2(p_W, points_[k], tangent_[k], seg_len_[k]);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  // a large jump: fall back to a global search ahead of the cursor
  if (best_d2 > jump_distance * jump_distance && last + 1 < n_seg) {
    projectGlobal(p_W, out, first);
  } else {
    projectOnSegment(p_W, best, out);
  }
  if (advance) {
    cursor.segment = std::max(cursor.segment, out.segment);
    cursor.s_max = std::max(cursor.s_max, out.s);
  }
}

}  // namespace rcmsim::control
