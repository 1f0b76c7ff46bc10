// Test utilities shared by the sim tests: a fixture that turns every MuJoCo warning or error
// into a test failure, and the paths of the shipped models.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

namespace rcmsim::sim::test {

/// Path of the world template in the source tree.
inline std::string worldTemplatePath() { return std::string(RCMSIM_MODEL_DIR) + "/world.xml.in"; }
/// Path of the arm URDF in the source tree.
inline std::string armUrdfPath() { return std::string(RCMSIM_MODEL_DIR) + "/arm.urdf"; }

/// Fixture: while a test runs, a MuJoCo warning adds a failure and a MuJoCo error adds a failure
/// and throws (MuJoCo must not continue after mju_error). The previous handlers are restored.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_error_ = mju_user_error;
    saved_warning_ = mju_user_warning;
    mju_user_error = onError;
    mju_user_warning = onWarning;
  }
  void TearDown() override {
    mju_user_error = saved_error_;
    mju_user_warning = saved_warning_;
  }

 private:
  static void onWarning(const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; }
  static void onError(const char* msg) {
    ADD_FAILURE() << "MuJoCo error: " << msg;
    throw std::runtime_error(std::string("MuJoCo error: ") + msg);
  }
  void (*saved_error_)(const char*) = nullptr;
  void (*saved_warning_)(const char*) = nullptr;
};

}  // namespace rcmsim::sim::test
