// Scenario values applied to the MuJoCo world template at load time.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/patient_geometry.hpp"

namespace rcmsim::sim {

/// Physical parameters of the simulated world that a scenario may change. Frames: W is the
/// world (z up, arm base at the origin); R the trocar frame of control::trocarFrameWorld().
struct WorldConfig {
  double timestep{0.001};                          ///< s, physics time step (> 0, <= 0.01)
  double tool_length{0.20};                        ///< m, flange origin to tool tip along flange +z
  double tool_radius{0.003};                       ///< m, tool shaft radius
  Eigen::Vector3d incision_W{0.55, 0.0, 0.25};     ///< m, nominal incision point in W
  Eigen::Vector3d tissue_normal_W{0.0, 0.0, 1.0};  ///< outward tissue normal in W (normalised)
  double trocar_stiffness{500.0};  ///< N/m, lateral (tissue-plane) spring of the trocar
  double trocar_damping{5.0};      ///< N s/m, lateral damper of the trocar
  std::optional<double> trocar_normal_stiffness{};  ///< N/m, along the normal; unset: lateral value
  std::optional<double> trocar_normal_damping{};  ///< N s/m, along the normal; unset: lateral value
  double trocar_clearance{0.0005};                ///< m, radial gap between tool shaft and ring
  double trocar_mass{0.1};                        ///< kg, moving mass of the trocar ring
  double trocar_tilt_stiffness{0.002};         ///< N m/rad, spring of the cannula's tilt hinges
  double trocar_tilt_damping{2e-4};            ///< N m s/rad, damper of the cannula's tilt hinges
  double trocar_ring_tube_radius{0.002};          ///< m, radius of each ring capsule
  int trocar_ring_segments{12};                   ///< number of capsules in the ring (8..32)
  double trocar_friction{0.1};                    ///< tool/ring sliding friction coefficient (>= 0)
  /// m, the tool/ring pairs' margin and gap (>= 0, <= 1e-3): MuJoCo reports the shaft within
  /// this distance of a ring capsule as a contact in the gap, which exerts no force; the plant
  /// reads it to split the next physics step before the contact starts (DynamicPlant)
  double trocar_contact_lookahead{2e-5};
  /// The arm's MJCF fragments (description::generateArmMjcf): <mesh> assets, the body tree
  /// (holding the line ${tool_body} in the tool body) and the velocity servos act1..actN.
  std::string arm_assets;
  std::string arm_bodies;
  std::string arm_actuators;
  /// The patient on the table (docs/patient.md); unset: none, the tissue plate is drawn instead.
  std::optional<control::PatientGeometry> patient;
  /// m, world: points the overview camera frames (the arm at its start, the path, the patient);
  /// empty: the fixed overview camera of a scene without them.
  std::vector<Eigen::Vector3d> scene_points_W;
  /// rad, initial joint angles, one per arm joint (base to tip); must lie inside their ranges
  control::JointVector q_initial;

  /// Normal-direction trocar stiffness in N/m (trocar_normal_stiffness or the lateral value).
  double normalStiffness() const { return trocar_normal_stiffness.value_or(trocar_stiffness); }
  /// Normal-direction trocar damping in N s/m (trocar_normal_damping or the lateral value).
  double normalDamping() const { return trocar_normal_damping.value_or(trocar_damping); }

  /// Throws std::invalid_argument naming the field, its value and the expectation, e.g.
  /// "trocar_stiffness: -3 must be > 0 N/m"; also when the arm fragments are missing.
  void validate() const;
};

}  // namespace rcmsim::sim
