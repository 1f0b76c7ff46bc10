// Shared fixtures of the control tests: the shipped arm, the default scene, tolerances, RNG.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <random>
#include <vector>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/description/urdf_loader.hpp"

namespace rcmsim::control::test {

/// Tolerances in one place, so that they are easy to tighten.
struct Tol {
  static constexpr double kExact = 1e-12;       ///< identities that hold to rounding (relative)
  static constexpr double kProjector = 1e-13;   ///< projector identities (absolute, unit-scale)
  static constexpr double kFdStep = 6e-6;       ///< ~cbrt(machine epsilon), central differences
  static constexpr double kFdRelative = 1e-8;   ///< ~ step^2 * O(1) third derivative, relative
};

/// Returns the shipped 7-DOF arm (models/arm.urdf).
inline ArmModel loadArm() { return description::loadArmModelFromUrdf(RCMSIM_MODEL_DIR "/arm.urdf"); }

/// Default configuration q (rad) of the scene.
inline JointVector defaultQ() {
  JointVector q;
  q << 0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8;
  return q;
}

/// Default incision point (m, world).
inline Eigen::Vector3d defaultIncision() { return {0.55, 0.0, 0.25}; }

/// Default tool: 0.20 m along the flange z-axis.
inline ToolModel defaultTool() {
  ToolModel t;
  t.length = 0.20;
  t.axis_F = Eigen::Vector3d::UnitZ();
  return t;
}

/// Returns a seeded generator and prints its seed, so that a failure is reproducible.
inline std::mt19937 seededRng(unsigned seed) {
  std::cout << "[ seed     ] " << seed << std::endl;
  return std::mt19937(seed);
}

/// Returns a vector with entries uniform in [-scale, scale].
inline Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> U(-scale, scale);
  return {U(rng), U(rng), U(rng)};
}

/// Returns a random unit vector.
inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
  Eigen::Vector3d v;
  do {
    v = randomVector(rng);
  } while (v.norm() < 0.1);
  return v.normalized();
}

}  // namespace rcmsim::control::test
