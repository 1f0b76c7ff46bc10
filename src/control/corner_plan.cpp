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

Eigen::Vector3d CornerPlan::direction(const PathProjection& pr, double w_next) {
  const std::size_t k = pr.segment;
  // a window closes when its turn is done or the tip has gone on to a later segment
  if (window_vertex_ != kNone && (lambda_ >= 1.0 || k > window_vertex_)) window_vertex_ = kNone;
  const std::size_t j_next = k + 1;
  if (window_vertex_ == kNone && j_next + 1 < path_->size()) {
    const double w = std::min(w_next, maxWindow(j_next));
    const double D = path_->arcLengthAt(j_next) - pr.s;
    if (w > 0.0 && D <= w) {
      window_vertex_ = j_next;
      window_w_ = w;
      lambda_ = std::clamp(0.5 - 0.5 * D / w, 0.0, 1.0);  // late windows start part-way
    }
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
