#include "rcmsim/description/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rcmsim::description {
namespace {

const std::string kArm = RCMSIM_MODEL_DIR "/arm.urdf";

TEST(UrdfLoader, ReadsTheShippedArmsSevenJointsAndLimits) {
  const control::ArmModel arm = loadArmModelFromUrdf(kArm);
  EXPECT_NO_THROW(arm.validate());
  // the Panda's published limits, as written in models/arm.urdf
  EXPECT_DOUBLE_EQ(arm.joints[0].q_min, -2.8973);
  EXPECT_DOUBLE_EQ(arm.joints[0].q_max, 2.8973);
  EXPECT_DOUBLE_EQ(arm.joints[1].q_min, -1.7628);
  EXPECT_DOUBLE_EQ(arm.joints[3].q_max, -0.0698);
  EXPECT_DOUBLE_EQ(arm.joints[0].qd_max, 2.175);
  EXPECT_DOUBLE_EQ(arm.joints[6].qd_max, 2.61);
  EXPECT_EQ(arm.joints[0].name, "joint1");
  EXPECT_EQ(arm.joints[6].name, "joint7");
  for (const auto& j : arm.joints) EXPECT_NEAR(j.axis_J.norm(), 1.0, 1e-12) << j.name;
}

// a two-link chain: too few revolute joints for the 7-DOF control core
const char* kShortChain = R"(<robot name="short">
  <link name="base"/><link name="l1"/><link name="flange"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="flange"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)";

TEST(UrdfLoader, RefusesWhatIsNotASevenJointChainWithOneLineNamingTheSource) {
  try {
    loadArmModelFromUrdfString(kShortChain, "short.urdf");
    FAIL() << "expected UrdfError";
  } catch (const UrdfError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("short.urdf"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_THROW(loadArmModelFromUrdfString("<robot", "broken.urdf"), UrdfError);
  EXPECT_THROW(loadArmModelFromUrdf("/nonexistent/arm.urdf"), UrdfError);
  EXPECT_THROW(loadArmModelFromUrdf(kArm, "no_such_link"), UrdfError);
}

}  // namespace
}  // namespace rcmsim::description
