#include "rcmsim/control/corner_plan.hpp"

#include <algorithm>
#include <cmath>

namespace rcmsim::control {
double CornerPlan::cornerScale(double u, double v, double dK, double tolerance, double w_max) {
  if (!(u > 0.0) || !(v > 0.0)) return 1.0;
  double s = 1.0;
  if (dK > 0.0) s = std::min(s, std::sqrt(8.0 * tolerance / (v * dK * u)));
  s = std::min(s, std::sqrt(2.0 * w_max / (v * u)));
  return s;
}

double CornerPlan::brakingTarget(double sigma_c, double D, double r, double v) {
  if (!(v > 0.0)) return 1.0;
  const double s2 = sigma_c * sigma_c + 2.0 * r * std::max(D, 0.0) / v;
  return std::min(1.0, std::sqrt(s2));
}

double CornerPlan::maxWindow(std::size_t j) const {
  if (j == 0 || j + 1 >= path_->size()) return 0.0;
  const double l1 = path_->arcLengthAt(j) - path_->arcLengthAt(j - 1);
  const double l2 = path_->arcLengthAt(j + 1) - path_->arcLengthAt(j);
  return 0.45 * std::min(l1, l2);
}

void CornerPlan::open(std::size_t j, double w) {
  window_vertex_ = j;
  window_w_ = w;
  lambda_ = 0.0;  // from K1, even when opened late: the command stays continuous
}

Eigen::Vector3d CornerPlan::direction(const PathProjection& pr, double w_next) {
  const std::size_t k = pr.segment;
  // a window closes when its turn is done and the tip is past the vertex (a tip that lags the
  // commanded turn keeps K2 until it gets there), or once the tip is two segments further on
  if (window_vertex_ != kNone && k >= window_vertex_ &&
      (lambda_ >= 1.0 || k > window_vertex_ + 1)) {
    handled_vertex_ = std::max(handled_vertex_, window_vertex_);
    window_vertex_ = kNone;
  }
  // the vertex behind: a tip that cut inside the corner (or ran on during the last turn) can
  // reach segment k before the window of vertex k opened; it turns now
  if (window_vertex_ == kNone && k >= 1 && handled_vertex_ < k) {
    const double w = planned_vertex_ == k ? planned_w_ : std::min(w_next, maxWindow(k));
    if (w > 0.0) {
      open(k, w);
    } else {
      handled_vertex_ = k;
    }
  }
  // the vertex ahead
  const std::size_t j_next = k + 1;
  if (window_vertex_ == kNone && j_next + 1 < path_->size()) {
    const double w = std::min(w_next, maxWindow(j_next));
    planned_vertex_ = j_next;
    planned_w_ = w;
    if (w > 0.0 && path_->arcLengthAt(j_next) - pr.s <= w) open(j_next, w);
  }
  if (window_vertex_ == kNone) return pr.K_s;
  const std::size_t j = window_vertex_;
  return (1.0 - lambda_) * path_->tangent(j - 1) + lambda_ * path_->tangent(j);
}

void CornerPlan::advance(double ds) {
  if (window_vertex_ == kNone) return;
  lambda_ = std::min(1.0, lambda_ + std::max(ds, 0.0) / (2.0 * window_w_));
}

}  // namespace rcmsim::control
