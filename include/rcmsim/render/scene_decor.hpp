// Decorations added to the MuJoCo scene: reference path, tool-tip trace, incision marker.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

namespace rcmsim::render {

/// Colours (RGBA in [0, 1]) and sizes of the scene decorations.
struct DecorStyle {
  std::array<float, 4> path_rgba{0.05f, 0.85f, 0.10f, 1.0f};      ///< reference path, green
  std::array<float, 4> trace_rgba{1.00f, 0.15f, 0.85f, 1.0f};     ///< tool-tip trace, magenta
  std::array<float, 4> incision_rgba{1.00f, 0.85f, 0.00f, 1.0f};  ///< incision marker, yellow
  std::array<float, 4> clearance_rgba{1.00f, 0.35f, 0.05f, 1.0f};  ///< the closest-link line, orange
  double line_width_px{3.0};        ///< px, width of path and trace lines (> 0)
  double incision_radius_m{0.006};  ///< m, radius of the incision marker sphere (> 0)

  /// Throws RenderError naming the field when a value is unusable.
  void validate() const;
};

/// Geometry drawn on top of the simulated bodies, as MuJoCo decor geoms (mjGEOM_LINE segments
/// of constant pixel width and one sphere).
///
/// Storage is preallocated: the reference path is decimated to at most kMaxPathSegments
/// segments when set, and the tip trace is a ring of the last kTraceCapacity points, a point
/// being stored only when it lies at least trace_min_spacing_m from the previous one. Pushing
/// tip points and appending to a scene never allocate. Positions are world-frame metres.
class SceneDecor {
 public:
  static constexpr int kMaxPathSegments = 1000;
  static constexpr int kTraceCapacity = 1000;
  /// Upper bound on the number of geoms appendTo() adds.
  static constexpr int kMaxGeoms = kMaxPathSegments + kTraceCapacity + 2;

  /// Creates empty decorations; trace_min_spacing_m (m, >= 0) thins the tip trace.
  explicit SceneDecor(const DecorStyle& style = {}, double trace_min_spacing_m = 2e-4);

  /// Sets the reference path polyline (world, m), decimating it to kMaxPathSegments segments.
  void setReferencePath(const std::vector<Eigen::Vector3d>& points_W);
  /// Sets the nominal incision point marker (world, m).
  void setIncisionPoint(const Eigen::Vector3d& p_WR);
  /// Removes the incision marker.
  void clearIncisionPoint();
  /// The line from the arm's nearest point a_W to the patient's or table's b_W (world, m);
  /// `show` false removes it.
  void setClearanceLine(bool show, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W);
  /// Adds a tool-tip point to the trace ring (world, m); never allocates.
  void pushTipPoint(const Eigen::Vector3d& p_WT);
  /// Empties the tip trace.
  void clearTrace();
  /// Enables or disables each decoration.
  void setVisible(bool path, bool trace, bool incision);

  /// Number of reference path points kept after decimation.
  int pathPointCount() const { return path_count_; }
  /// Number of tip points in the trace ring.
  int tracePointCount() const { return trace_count_; }
  /// The style in use.
  const DecorStyle& style() const { return style_; }

  /// Appends the decor geoms to scn after mjv_updateScene; stops silently when the scene is
  /// full and returns the number of geoms added.
  int appendTo(mjvScene* scn) const;

 private:
  DecorStyle style_;
  double trace_min_spacing_m_;
  std::vector<Eigen::Vector3d> path_W_;  // capacity kMaxPathSegments + 1
  int path_count_{0};
  bool has_clearance_{false};
  Eigen::Vector3d clearance_a_W_{Eigen::Vector3d::Zero()}, clearance_b_W_{Eigen::Vector3d::Zero()};
  std::vector<Eigen::Vector3d> trace_W_;  // ring, capacity kTraceCapacity
  int trace_head_{0};                     // index of the next write
  int trace_count_{0};
  Eigen::Vector3d p_WR_{Eigen::Vector3d::Zero()};
  bool has_incision_{false};
  bool show_path_{true}, show_trace_{true}, show_incision_{true};
};

}  // namespace rcmsim::render
