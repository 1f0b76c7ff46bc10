#include "rcmsim/sim/world_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcmsim::sim {
namespace {

[[noreturn]] void fail(const std::string& field, double value, const std::string& expectation) {
  std::ostringstream os;
  os << field << ": " << value << " must be " << expectation;
  throw std::invalid_argument(os.str());
}

void requireRange(const std::string& field, double v, double lo_exclusive, double hi_inclusive,
                  const std::string& unit) {
  if (!std::isfinite(v) || !(v > lo_exclusive) || !(v <= hi_inclusive)) {
    std::ostringstream os;
    os << "in (" << lo_exclusive << ", " << hi_inclusive << "] " << unit;
    fail(field, v, os.str());
  }
}

void requireNonNegative(const std::string& field, double v, const std::string& unit) {
  if (!std::isfinite(v) || !(v >= 0.0)) fail(field, v, ">= 0 " + unit);
}

void requirePositive(const std::string& field, double v, const std::string& unit) {
  if (!std::isfinite(v) || !(v > 0.0)) fail(field, v, "> 0 " + unit);
}

}  // namespace

void WorldConfig::validate() const {
  requireRange("timestep", timestep, 0.0, 0.01, "s");
  requireRange("tool_length", tool_length, 0.0, 2.0, "m");
  requireRange("tool_radius", tool_radius, 0.0, 0.02, "m");
  if (!incision_W.allFinite()) {
    throw std::invalid_argument("incision_W: must be a finite point (m)");
  }
  if (!tissue_normal_W.allFinite() || !(tissue_normal_W.norm() > 1e-9)) {
    std::ostringstream os;
    os << "tissue_normal_W: [" << tissue_normal_W.transpose()
       << "] must be a finite non-zero vector (it is normalised)";
    throw std::invalid_argument(os.str());
  }
  requirePositive("trocar_stiffness", trocar_stiffness, "N/m");
  requireNonNegative("trocar_damping", trocar_damping, "N s/m");
  if (trocar_normal_stiffness) {
    requirePositive("trocar_normal_stiffness", *trocar_normal_stiffness, "N/m");
  }
  if (trocar_normal_damping) {
    requireNonNegative("trocar_normal_damping", *trocar_normal_damping, "N s/m");
  }
  if (!std::isfinite(trocar_clearance) || !(trocar_clearance >= 0.0) ||
      !(trocar_clearance <= 0.01)) {
    fail("trocar_clearance", trocar_clearance, "in [0, 0.01] m");
  }
  requireRange("trocar_mass", trocar_mass, 0.0, 10.0, "kg");
  requireNonNegative("trocar_tilt_stiffness", trocar_tilt_stiffness, "N m/rad");
  requireNonNegative("trocar_tilt_damping", trocar_tilt_damping, "N m s/rad");
  requireRange("trocar_ring_tube_radius", trocar_ring_tube_radius, 0.0, 0.02, "m");
  if (trocar_ring_segments < 8 || trocar_ring_segments > 32) {
    fail("trocar_ring_segments", trocar_ring_segments, "in [8, 32]");
  }
  requireNonNegative("trocar_friction", trocar_friction, "(dimensionless)");
  if (!std::isfinite(trocar_contact_lookahead) || !(trocar_contact_lookahead >= 0.0) ||
      !(trocar_contact_lookahead <= 1e-3)) {
    fail("trocar_contact_lookahead", trocar_contact_lookahead, "in [0, 0.001] m");
  }
  if (patient) patient->validate();
  for (const Eigen::Vector3d& p : scene_points_W) {
    if (!p.allFinite()) throw std::invalid_argument("scene_points_W: every point must be finite");
  }
  if (arm_bodies.empty() || arm_actuators.empty()) {
    throw std::invalid_argument("arm_bodies: the world needs the arm's generated MJCF");
  }
  if (q_initial.size() < control::kMinArmDof) {
    fail("q_initial", static_cast<double>(q_initial.size()), "one angle per arm joint (6 or 7)");
  }
  for (int i = 0; i < q_initial.size(); ++i) {
    if (!std::isfinite(q_initial[i])) {
      fail("q_initial[" + std::to_string(i) + "]", q_initial[i], "finite (rad)");
    }
  }
}

}  // namespace rcmsim::sim
