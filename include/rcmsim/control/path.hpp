// A 3D polyline path in the world frame with global and windowed nearest-point projection.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace rcmsim::control {

/// Projection of a point on the path (all in the world frame W, SI units).
struct PathProjection {
  std::size_t segment{0};                        ///< index k of the segment M_k -> M_k+1
  double t{0.0};                                 ///< m, distance of S from M_k along the segment
  double s{0.0};                                 ///< m, arc length of S from the path start
  Eigen::Vector3d p_WS{Eigen::Vector3d::Zero()};  ///< projected point S
  Eigen::Vector3d d_W{Eigen::Vector3d::Zero()};   ///< d = T - S, m
  double distance{0.0};                          ///< m, |d|
  Eigen::Vector3d K_s{Eigen::Vector3d::UnitX()};  ///< unit tangent of the segment (eq 21)
  Eigen::Vector3d C{Eigen::Vector3d::Zero()};     ///< 1/m, curvature vector K_s x dK/ds (eq 25)
  double curvature{0.0};                         ///< 1/m, |C|
};

/// State of the windowed search: the segment the follower is on. Progress never goes back.
struct PathCursor {
  std::size_t segment{0};  ///< current segment index
  double s_max{0.0};       ///< m, largest arc length reached so far
};

/// An immutable polyline M_0 ... M_n-1 (n >= 2, no zero-length segment) in the world frame.
/// Curvature at segment k follows eq (21)-(25) with the neighbouring tangents K- (segment k-1)
/// and K+ (segment k+1): dK/ds = (K+ - K-)/(2 Ds), 2 Ds the arc length between the midpoints of
/// segments k-1 and k+1, and C = K_s x dK/ds, so that dK/ds = C x K_s (eq 24). At the ends the
/// missing neighbour is replaced by segment k itself (one-sided difference).
class Path {
 public:
  /// Builds the path; throws std::invalid_argument for fewer than 2 points, a non-finite point,
  /// or two consecutive points closer than min_segment_length (m), naming the offending index.
  explicit Path(std::vector<Eigen::Vector3d> points_W, double min_segment_length = 1e-9);

  /// Returns the number of points.
  std::size_t size() const { return points_.size(); }
  /// Returns the number of segments (size() - 1).
  std::size_t segmentCount() const { return points_.size() - 1; }
  /// Returns point k (m, world).
  const Eigen::Vector3d& point(std::size_t k) const { return points_[k]; }
  /// Returns the unit tangent of segment k (M_k -> M_k+1).
  const Eigen::Vector3d& tangent(std::size_t k) const { return tangent_[k]; }
  /// Returns the total arc length (m).
  double length() const { return s_.back(); }
  /// Returns the arc length (m) of point k from the start.
  double arcLengthAt(std::size_t k) const { return s_[k]; }

  /// Returns the distance (m) from p_W to the path by a global search over all segments.
  double distanceTo(const Eigen::Vector3d& p_W) const;

  /// Projects p_W on segment k only and fills `out` (tangent and curvature of segment k).
  void projectOnSegment(const Eigen::Vector3d& p_W, std::size_t k, PathProjection& out) const;

  /// Global nearest-point search over segments [first, end); ties go to the later segment.
  void projectGlobal(const Eigen::Vector3d& p_W, PathProjection& out, std::size_t first = 0) const;

  /// Windowed nearest-point search used by the follower: segments cursor.segment ...
  /// cursor.segment + window (never behind the cursor, ties to the later one); when the best
  /// distance exceeds jump_distance (m) it falls back to a global search ahead of the cursor.
  /// Updates cursor (segment and s_max never decrease) when `advance` is true. O(window).
  void projectWindowed(const Eigen::Vector3d& p_W, PathCursor& cursor, int window,
                       double jump_distance, PathProjection& out, bool advance = true) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3d> tangent_;    // per segment, unit
  std::vector<double> seg_len_;             // per segment, m
  std::vector<double> s_;                   // per point, arc length, m
  std::vector<Eigen::Vector3d> curvature_;  // per segment, C, 1/m
};

}  // namespace rcmsim::control
