#include "rcmsim/control/controller_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace rcmsim::control {
namespace {

std::string messageOf(const ControllerConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerConfig, DefaultsAreThePapersExperiment) {
  const ControllerConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.lambda, 10.0);
  EXPECT_EQ(c.approach_gain, 0.3);
  EXPECT_EQ(c.beta, -10.0);
  EXPECT_EQ(c.v_tissue, 0.003);
  EXPECT_EQ(c.approach_tolerance, 1e-4);
}

TEST(ControllerConfig, RejectsBadValuesNamingFieldValueAndExpectation) {
  ControllerConfig c;
  c.beta = 3.0;
  EXPECT_EQ(messageOf(c), "control.beta: 3 must be < 0 1/s");
  c = ControllerConfig{};
  c.lambda = -1.0;
  EXPECT_EQ(messageOf(c), "control.lambda: -1 must be > 0 1/s");
  c = ControllerConfig{};
  c.v_tissue = 0.0;
  EXPECT_EQ(messageOf(c), "control.v_tissue: 0 must be > 0 m/s");
  c = ControllerConfig{};
  c.path_window_segments = 0;
  EXPECT_EQ(messageOf(c), "control.path_window_segments: 0 must be >= 1");
  c = ControllerConfig{};
  c.max_misalignment = 2.0;
  EXPECT_NE(messageOf(c).find("control.max_misalignment: 2 must be in (0, 1.5) rad"), std::string::npos);
}

}  // namespace
}  // namespace rcmsim::control
