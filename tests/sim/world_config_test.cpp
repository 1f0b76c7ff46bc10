#include "rcmsim/sim/world_config.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace rcmsim::sim {
namespace {

// a config with a (stand-in) arm: the checks here are those of the scalar fields
WorldConfig withArm() {
  WorldConfig cfg;
  cfg.arm_bodies = "<body/>";
  cfg.arm_actuators = "<velocity/>";
  cfg.q_initial = control::JointVector::Zero(7);
  return cfg;
}

std::string validationMessage(const std::function<void(WorldConfig&)>& edit) {
  WorldConfig cfg = withArm();
  edit(cfg);
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorldConfig, DefaultsAreValidOnceAnArmIsGiven) {
  EXPECT_NO_THROW(withArm().validate());
  EXPECT_THROW(WorldConfig{}.validate(), std::invalid_argument);  // no arm
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.q_initial.resize(5); }),
            "q_initial: 5 must be one angle per arm joint (6 or 7)");
  EXPECT_DOUBLE_EQ(WorldConfig{}.normalStiffness(), 500.0);
  EXPECT_DOUBLE_EQ(WorldConfig{}.normalDamping(), 5.0);
}

TEST(WorldConfig, NormalValuesOverrideLateralOnes) {
  WorldConfig cfg;
  cfg.trocar_normal_stiffness = 1200.0;
  cfg.trocar_normal_damping = 0.0;
  EXPECT_DOUBLE_EQ(cfg.normalStiffness(), 1200.0);
  EXPECT_DOUBLE_EQ(cfg.normalDamping(), 0.0);
}

TEST(WorldConfig, MessagesNameFieldValueAndExpectation) {
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_stiffness = -3; }),
            "trocar_stiffness: -3 must be > 0 N/m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.timestep = 0.05; }),
            "timestep: 0.05 must be in (0, 0.01] s");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.tool_radius = 0; }),
            "tool_radius: 0 must be in (0, 0.02] m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_damping = -1; }),
            "trocar_damping: -1 must be >= 0 N s/m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_normal_stiffness = 0.0; }),
            "trocar_normal_stiffness: 0 must be > 0 N/m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_clearance = -0.001; }),
            "trocar_clearance: -0.001 must be in [0, 0.01] m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_contact_lookahead = 0.002; }),
            "trocar_contact_lookahead: 0.002 must be in [0, 0.001] m");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.trocar_ring_segments = 4; }),
            "trocar_ring_segments: 4 must be in [8, 32]");
  EXPECT_EQ(validationMessage([](WorldConfig& c) { c.q_initial[2] = std::nan(""); }),
            "q_initial[2]: nan must be finite (rad)");
  EXPECT_NE(validationMessage([](WorldConfig& c) {
              c.tissue_normal_W.setZero();
            }).find("tissue_normal_W"),
            std::string::npos);
  EXPECT_NE(validationMessage([](WorldConfig& c) {
              c.tool_length = std::nan("");
            }).find("tool_length: nan"),
            std::string::npos);
}

}  // namespace
}  // namespace rcmsim::sim
