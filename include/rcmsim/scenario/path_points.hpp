// The reference path of a scenario as a polyline, in the trocar frame or the world.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::scenario {

/// Tolerance (m) for "paths begin at the incision point": |first point| in the trocar frame.
constexpr double kPathStartTolerance = 1e-6;
/// Tolerance (m) for "inside the body": z_R <= this for every point.
constexpr double kPathInsideTolerance = 1e-9;
/// Consecutive points closer than this (m) form a zero-length segment, which is an error.
constexpr double kPathMinSegment = 1e-9;

/// The points of a helix/circle path in the trocar frame (m): origin, (0,0,-entry_depth), the
/// radial lead-in end (radius,0,-entry_depth), then ceil(turns*points_per_turn) points at equal
/// angle steps, p(theta) = (r cos theta, r sin theta, -entry_depth - pitch*theta/(2 pi)).
/// No validation (callers validate the HelixConfig first).
std::vector<Eigen::Vector3d> helixPointsTrocar(const HelixConfig& helix, bool descending);

/// The reference polyline in the trocar frame (m), after checking it: at least two points, no
/// zero-length segment, every point inside (z_R <= kPathInsideTolerance), the first point at the
/// incision point (within kPathStartTolerance), no point farther from the incision point than the
/// tool length. Throws ScenarioError naming scenario.source and e.g. `path.points[2]`.
std::vector<Eigen::Vector3d> pathPointsTrocar(const Scenario& scenario);

/// The same checked polyline in the world frame (m): p_W = X_WR * p_R with X_WR from
/// control::trocarFrameWorld(trocar.position, trocar.normal).
std::vector<Eigen::Vector3d> pathPointsWorld(const Scenario& scenario);

}  // namespace rcmsim::scenario
