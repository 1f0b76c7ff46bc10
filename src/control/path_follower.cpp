#include "rcmsim/control/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace rcmsim::control {

double pathFollowingAlpha(double beta, double distance, double v_tissue) {
  // Algorithm 2's guard, then eq (35) with the corrected sign
  const double bd2 = (beta * distance) * (beta * distance);
  const double v2 = v_tissue * v_tissue;
  if (bd2 > v2) return 0.0;
  return std::sqrt(v2 - bd2);
}

void PathFollower::step(const Eigen::Vector3d& p_WT, double beta, double v_tissue,
                        double end_tolerance, int window, double jump_distance,
                        PathFollowerOutput& out) {
  // nearest point, tangent and curvature; the cursor only moves forward
  path_->projectWindowed(p_WT, cursor_, window, jump_distance, out.projection, true);
  const PathProjection& pr = out.projection;
  const double length = path_->length();
  if (cursor_.s_max >= length - end_tolerance) at_end_ = true;
  out.at_end = at_end_;
  out.progress = at_end_ ? 1.0 : std::clamp(cursor_.s_max / length, 0.0, 1.0);
  if (at_end_) {
    out.alpha = 0.0;
    out.v_t_W.setZero();
    return;
  }
  // v_t = alpha K_s + beta d
  out.alpha = pathFollowingAlpha(beta, pr.distance, v_tissue);
  out.v_t_W = out.alpha * pr.K_s + beta * pr.d_W;
}

void PathFollower::peek(const Eigen::Vector3d& p_WT, int window, double jump_distance,
                        PathProjection& out) const {
  PathCursor c = cursor_;
  path_->projectWindowed(p_WT, c, window, jump_distance, out, false);
}

}  // namespace rcmsim::control
