// The arm's clearance to the patient and the table: the smallest distance from each arm link,
// the flange and the tool (outside the port) to the abdomen and the table, every step.
#pragma once

#include <mujoco/mujoco.h>

#include <limits>
#include <string>
#include <vector>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/sim/mujoco_ptr.hpp"
#include "rcmsim/control/patient_geometry.hpp"
#include "rcmsim/sim/world_layout.hpp"

namespace rcmsim::sim {

/// The nearest pair of one step: a point of the arm and a point of the patient or table.
struct ClearanceSample {
  double distance_m{0.0};  ///< m, signed: < 0 when a part is inside an obstacle
  int part{-1};            ///< index into ClearanceMonitor::partNames(), -1 when none measured
  control::PatientBody body{control::PatientBody::kNone};
  Eigen::Vector3d p_W_part{Eigen::Vector3d::Zero()};  ///< m, world: the part's nearest point
  Eigen::Vector3d p_W_body{Eigen::Vector3d::Zero()};  ///< m, world: the obstacle's nearest point
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};  ///< 1, world: from the obstacle to the part
  int moved_by{0};  ///< the part moves with arm joints 1..moved_by (0: the welded base)
};

/// One step's clearance: the nearest pair of all parts, and of the arm alone (its links and the
/// flange: the parts the clearance task can move; the tool's shaft is held by the RCM).
struct ClearanceMeasurement {
  ClearanceSample nearest;      ///< every part (the metrics, the CSV, the abort)
  ClearanceSample nearest_arm;  ///< the links and the flange (the clearance task)
};

/// Measures the clearance of the arm in a compiled rcmsim world with a patient. Each part (the
/// base link, each moving link, "flange", "tool") is a set of points with a radius, taken from
/// its collision geometry (the URDF's <collision>; its <visual> where it has none): a mesh's
/// vertices, a capsule's axis every 5 mm with its radius, a sphere's centre, a cylinder's and a
/// box's edges every 5 mm. The tool is its shaft from the flange to `port_exclusion_m` above the
/// incision point along the axis: below that the shaft is in the trocar's cannula and housing,
/// which stand out of the skin, by design. Distances are
/// exact to each point (control::PatientGeometry); between mesh vertices a curved obstacle can be nearer
/// by the sagitta, under 0.3 mm for the shipped Panda's meshes on the default abdomen.
/// Each step it poses the geoms with MuJoCo's kinematics at the arm's joints, and finds the
/// nearest pair by branch and bound (a part's bounding sphere first). No allocation per step.
class ClearanceMonitor {
 public:
  /// `m` must be the world of `layout` (resolveWorldLayout) and outlive the monitor.
  ClearanceMonitor(const mjModel* m, const WorldLayout& layout, const control::PatientGeometry& patient,
                   double port_exclusion_m = 0.05);
  /// The parts' names: the arm's body names base to tip, then "flange" and "tool".
  const std::vector<std::string>& partNames() const { return part_names_; }
  /// The clearance at joint angles q (rad, the arm's joints) with the incision at p_W_incision.
  /// With `parts` it also brings each part's smallest distance so far (partMinima()) up to
  /// date, with `t_s` as the time of a new minimum (a run does so every 10th step: each part's
  /// distance to within what it moves in 10 ms).
  void measure(const control::JointVector& q, const Eigen::Vector3d& p_W_incision,
               ClearanceMeasurement& out, bool parts = false, double t_s = 0.0);
  /// Each part's smallest distance so far (m, +inf: never measured), what to and when.
  struct PartMinimum {
    double min_m{std::numeric_limits<double>::infinity()};
    control::PatientBody body{control::PatientBody::kNone};
    double t_s{0.0};
  };
  const std::vector<PartMinimum>& partMinima() const { return part_min_; }
  /// Forgets the parts' minima (a new episode).
  void resetPartMinima();
  /// The patient geometry measured against.
  const control::PatientGeometry& patient() const { return patient_; }

 private:
  struct PointSet {
    int part{0};
    int geom{0};
    double radius{0.0};
    std::vector<Eigen::Vector3d> p_G;  // points in the geom frame
    Eigen::Vector3d centre_G{Eigen::Vector3d::Zero()};
    double bound{0.0};                 // bounding radius about centre_G, radius included
    bool shaft{false};                 // the tool shaft: points along its local z
    double half_length{0.0};           // the shaft's half length (m)
    // per step: the geom's pose in the patient frame, the set's lower bounds to each obstacle
    Eigen::Isometry3d X_PG{Eigen::Isometry3d::Identity()};
    double lb_table{0.0}, lb_abdomen{0.0};
  };
  void addGeom(int g, int part);

  const mjModel* m_;
  WorldLayout layout_;
  control::PatientGeometry patient_;
  double port_exclusion_m_;
  MjDataPtr d_;
  std::vector<std::string> part_names_;
  std::vector<int> part_moved_by_;
  std::vector<PointSet> sets_;
  std::vector<std::pair<double, int>> order_;  // per step: (lower bound, set index)
  std::vector<PartMinimum> part_min_;
};

}  // namespace rcmsim::sim
