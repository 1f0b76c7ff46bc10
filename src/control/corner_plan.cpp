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
  state_.window_vertex = j;
  state_.window_w = w;
  state_.lambda = 0.0;  // from K1, even when opened late: the command stays continuous
}

Eigen::Vector3d CornerPlan::direction(const PathProjection& pr, double w_next) {
  const std::size_t k = pr.segment;
  // a window closes when its turn is done and the tip is past the vertex (a tip that lags the
  // commanded turn keeps K2 until it gets there), or once the tip is two segments further on
  if (state_.window_vertex != kNone && k >= state_.window_vertex &&
      (state_.lambda >= 1.0 || k > state_.window_vertex + 1)) {
    state_.handled_vertex = std::max(state_.handled_vertex, state_.window_vertex);
    state_.window_vertex = kNone;
  }
  // the vertex behind: a tip that cut inside the corner (or ran on during the last turn) can
  // reach segment k before the window of vertex k opened; it turns now
  if (state_.window_vertex == kNone && k >= 1 && state_.handled_vertex < k) {
    const double w = state_.planned_vertex == k ? state_.planned_w : std::min(w_next, maxWindow(k));
    if (w > 0.0) {
      open(k, w);
    } else {
      state_.handled_vertex = k;
    }
  }
  // the vertex ahead
  const std::size_t j_next = k + 1;
  if (state_.window_vertex == kNone && j_next + 1 < path_->size()) {
    const double w = std::min(w_next, maxWindow(j_next));
    state_.planned_vertex = j_next;
    state_.planned_w = w;
    if (w > 0.0 && path_->arcLengthAt(j_next) - pr.s <= w) open(j_next, w);
  }
  if (state_.window_vertex == kNone) return pr.K_s;
  const std::size_t j = state_.window_vertex;
  return (1.0 - state_.lambda) * path_->tangent(j - 1) + state_.lambda * path_->tangent(j);
}

void CornerPlan::advance(double ds) {
  if (state_.window_vertex == kNone) return;
  state_.lambda = std::min(1.0, state_.lambda + std::max(ds, 0.0) / (2.0 * state_.window_w));
}

}  // namespace rcmsim::control
