// Timing of the path follower through the polyline's vertices: how slow the tip must be at each
// vertex, and how the direction of its velocity turns there, for an admissible joint command.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>

#include "rcmsim/control/path.hpp"

namespace rcmsim::control {

/// At a vertex the path's tangent jumps from K1 to K2. Through the pivot that is a step of the
/// joint velocities: dg = g(K2) - g(K1) at full speed (sigma = 1; g: the joint velocities that
/// the tangential tip velocity v_tissue K asks for). A step qd' = sigma dg is admissible when it
/// is spread over a time T >= sigma u, with
///   u = max_i max(|dg_i| / (m A_i), |dg_i| / (m J_i dt))   (s),
/// (acceleration sigma dg/T, and the jerk of its onset sigma dg/(T dt), within margin m of the
/// limits). The tip's velocity direction is therefore turned linearly from K1 to K2 across a
/// window of half-length w = sigma v T / 2 = sigma^2 v u / 2 of arc length centred on the vertex.
/// Its chord cuts the vertex by |dv| T / 8 = sigma^2 v |K2 - K1| u / 8, which must stay within
/// the corner tolerance, and the window must fit in both segments (w <= 0.45 of the shorter):
///   sigma_c = min(1, sqrt(8 tol / (v |K2 - K1| u)), sqrt(2 w_max / (v u))).
/// The tip must arrive at the window at sigma_c or less: the scale target at arc distance D
/// before it is sqrt(sigma_c^2 + 2 r D / v), r the braking rate of sigma (1/s). The path's end
/// is a vertex with K2 = 0 and no window: there sigma_c = min(1, dt / u).
/// The turn is linear in time: inside a window the blend fraction advances by the commanded arc
/// length over 2 w (advance()), not by the projection's arc length, which jumps where the tip
/// crosses the corner's bisector. The geometric path stays the user's polyline; only the timing
/// and this bounded cut change.
class CornerPlan {
 public:
  /// Plans on `path` (must outlive the plan).
  explicit CornerPlan(const Path& path) : path_(&path) {}
  /// Back to the state of a fresh plan (rewind): no window open, planned or turned through.
  void reset() { state_ = State{}; }

  /// Returns the direction (not unit inside a window) for the tip's tangential velocity at the
  /// projection `pr`: K1 + lambda (K2 - K1) inside the window of a vertex, the segment's tangent
  /// elsewhere. `w_next` (m) is the window half-length planned for the next vertex: its window
  /// opens when the tip comes within w_next of it, and keeps that length until it closes. A tip
  /// that cuts inside a corner can reach the next segment before that: the window then opens
  /// there, and so does the window of a vertex passed while the previous turn was still going
  /// on. A window always starts from K1, so that the commanded direction is continuous.
  Eigen::Vector3d direction(const PathProjection& pr, double w_next);
  /// Advances the open window's blend by the commanded arc length ds (m): lambda += ds / (2 w);
  /// the window closes at lambda = 1.
  void advance(double ds);

  /// The scale sigma_c at a vertex (see the class comment) for u (s), the speed v (m/s), the
  /// jump |K2 - K1|, the tolerance (m) and the largest window w_max (m).
  static double cornerScale(double u, double v, double dK, double tolerance, double w_max);
  /// The window half-length (m) at scale sigma for u (s) and v (m/s).
  static double windowHalfLength(double sigma, double u, double v) {
    return 0.5 * sigma * sigma * v * u;
  }
  /// The scale target at arc distance D (m) before a point to be passed at sigma_c, braking at
  /// rate r (1/s) from speed v (m/s): sqrt(sigma_c^2 + 2 r max(D, 0) / v), at most 1.
  static double brakingTarget(double sigma_c, double D, double r, double v);
  /// The largest window half-length at interior vertex j (m): 0.45 of the shorter segment.
  double maxWindow(std::size_t j) const;
  /// The vertex whose window is open, or kNone.
  std::size_t windowVertex() const { return state_.window_vertex; }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  /// Everything the plan changes as the tip moves: reset() re-assigns it whole, so a reset plan
  /// is a fresh one.
  struct State {
    std::size_t window_vertex{kNone};   ///< the vertex whose window is open
    double window_w{0.0};               ///< m, its window half-length
    double lambda{0.0};                 ///< 1, the blend K1 -> K2 inside the window
    std::size_t planned_vertex{kNone};  ///< the vertex ahead
    double planned_w{0.0};              ///< m, its planned window half-length
    std::size_t handled_vertex{0};      ///< the last vertex turned through (0: the start)
  };
  /// The plan's state (tests compare a reset plan with a fresh one).
  const State& state() const { return state_; }

 private:
  const Path* path_;
  State state_{};
  void open(std::size_t j, double w);
};

}  // namespace rcmsim::control
