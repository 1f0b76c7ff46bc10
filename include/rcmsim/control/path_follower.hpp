// Tip velocity of the 3D path following law (paper §2.2, Algorithm 2, eq 30 and corrected 35).
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/path.hpp"

namespace rcmsim::control {

/// One path-following step's output (world frame W).
struct PathFollowerOutput {
  PathProjection projection{};                  ///< nearest point S, d, K_s, curvature
  Eigen::Vector3d v_t_W{Eigen::Vector3d::Zero()};  ///< m/s, commanded tip velocity
  double alpha{0.0};                            ///< m/s, speed along the tangent
  double progress{0.0};                         ///< 1, s_max / length in [0, 1], never decreasing
  bool at_end{false};                           ///< true once S is within the end tolerance
};

/// Path following law: v_t = alpha K_s + beta d, with d = T - S (beta < 0, 1/s) and
///   alpha = sqrt(v_tissue^2 - (beta |d|)^2)  if (beta |d|)^2 <= v_tissue^2, else alpha = 0.
/// (Eq 35 as printed has a plus sign, which contradicts Algorithm 2's guard; with the minus sign
/// |v_t| = v_tissue while the tip is near the path, since K_s is orthogonal to d inside a
/// segment.) The nearest segment is found by Path::projectWindowed(); the follower owns the
/// cursor, so the progress never goes back and the tip cannot chatter between segments at a
/// corner. at_end is set once the arc length reached is within end_tolerance of the end; v_t is
/// then zero. No allocation per step.
class PathFollower {
 public:
  /// Creates a follower of `path`, which must outlive it.
  explicit PathFollower(const Path& path) : path_(&path) {}

  /// Rewinds to the path start.
  void reset() { cursor_ = PathCursor{}; at_end_ = false; }

  /// Computes v_t for the tip at p_WT (m) and advances the progress; see the class comment.
  void step(const Eigen::Vector3d& p_WT, double beta, double v_tissue, double end_tolerance,
            int window, double jump_distance, PathFollowerOutput& out);

  /// Projects p_WT with the window search without changing the follower's state.
  void peek(const Eigen::Vector3d& p_WT, int window, double jump_distance,
            PathProjection& out) const;

  /// Returns the path followed.
  const Path& path() const { return *path_; }
  /// Returns the cursor (current segment, largest arc length reached).
  const PathCursor& cursor() const { return cursor_; }

 private:
  const Path* path_;
  PathCursor cursor_{};
  bool at_end_{false};
};

/// Returns alpha (m/s) of the path following law for beta (1/s), |d| (m) and v_tissue (m/s).
double pathFollowingAlpha(double beta, double distance, double v_tissue);

}  // namespace rcmsim::control
