// The patient and the operating table as obstacles: an abdomen (the upper half of an ellipsoid)
// lying on a table (a box), with exact point distances for the clearance (docs/patient.md).
#pragma once

#include <Eigen/Geometry>

namespace rcmsim::control {

/// Which obstacle a distance is to.
enum class PatientBody { kNone, kTable, kAbdomen };

/// Returns "table", "abdomen" or "none".
const char* toString(PatientBody body);

/// The distance of a point to the nearer obstacle.
struct ObstacleDistance {
  double distance_m{0.0};  ///< m, signed: < 0 inside the obstacle
  PatientBody body{PatientBody::kNone};
  Eigen::Vector3d p_W_closest{Eigen::Vector3d::Zero()};  ///< m, world: nearest surface point
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};  ///< 1, world: unit direction from that point
                                                  ///< towards the query (the way out)
};

/// The patient frame P: origin at the centre of the abdomen's base on the table top, z up out
/// of the table, x across the table, y along it. The table top is the plane z = 0 of P.
struct PatientGeometry {
  Eigen::Isometry3d X_WP{Eigen::Isometry3d::Identity()};  ///< the patient frame in the world
  Eigen::Vector3d table_size{0.6, 1.9, 0.13};  ///< m, the table box's full extents in P (z: from
                                               ///< its top down)
  Eigen::Vector2d table_offset_P{0.0, 0.0};    ///< m, the table top's centre in P (x, y)
  Eigen::Vector3d abdomen_semi_axes{0.16, 0.2, 0.12};  ///< m, the ellipsoid's semi-axes in P

  /// Throws std::invalid_argument naming the field when a size is not finite and > 0.
  void validate() const;
  /// The nearer of the table and the abdomen to the world point p_W, with its closest point and
  /// the unit direction out of the obstacle. Exact for both (no sampling).
  ObstacleDistance distance(const Eigen::Vector3d& p_W) const;
  /// The signed distance to the table alone and to the abdomen alone (m).
  ObstacleDistance tableDistance(const Eigen::Vector3d& p_W) const;
  ObstacleDistance abdomenDistance(const Eigen::Vector3d& p_W) const;
  /// The same for a point p_P in the patient frame; the result is in P too.
  ObstacleDistance tableDistanceP(const Eigen::Vector3d& p_P) const;
  ObstacleDistance abdomenDistanceP(const Eigen::Vector3d& p_P) const;
  /// The abdomen's surface point above (x, y) of P and its outward unit normal, in the world.
  /// Returns false when (x, y) lies outside the abdomen's footprint.
  bool surfacePoint(const Eigen::Vector2d& xy_P, Eigen::Vector3d& p_W, Eigen::Vector3d& n_W) const;
  /// True when the world point lies strictly inside the abdomen (above the table top).
  bool insideAbdomen(const Eigen::Vector3d& p_W) const;
  /// The table box's centre in P and its half extents.
  Eigen::Vector3d tableCentreP() const;
  Eigen::Vector3d tableHalfSize() const { return 0.5 * table_size; }
};

/// The closest point of the ellipsoid with semi-axes e (each > 0), centred at the origin and
/// axis-aligned, to y, and the signed distance (< 0 inside). Exact to round-off (Eberly's
/// root-finding on the Lagrange parameter, bisection-safeguarded).
double pointEllipsoidDistance(const Eigen::Vector3d& e, const Eigen::Vector3d& y, Eigen::Vector3d& x);
/// The same in the plane: the ellipse with semi-axes e to y.
double pointEllipseDistance(const Eigen::Vector2d& e, const Eigen::Vector2d& y, Eigen::Vector2d& x);

}  // namespace rcmsim::control
