#include "rcmsim/sim/warnings.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

int g_warning_calls = 0;
void countingWarning(const char*) { ++g_warning_calls; }

// a tiny inline model: one pendulum
constexpr const char* kPendulum = R"(<mujoco>
  <worldbody><body><joint type="hinge" axis="0 1 0"/>
    <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.02"/></body></worldbody>
</mujoco>)";

TEST(Warnings, NoWarningOnAHealthyStep) {
  MjModelPtr m = loadModelFromString(kPendulum, "pendulum.xml");
  MjDataPtr d = makeData(m.get());
  mj_step(m.get(), d.get());
  EXPECT_EQ(firstWarningIndex(d.get()), -1);
  EXPECT_EQ(firstWarning(d.get()), "");
}

TEST(Warnings, BadQposIsReportedAndCleared) {
  void (*saved)(const char*) = mju_user_warning;
  mju_user_warning = countingWarning;
  MjModelPtr m = loadModelFromString(kPendulum, "pendulum.xml");
  MjDataPtr d = makeData(m.get());
  d->qpos[0] = std::nan("");
  mj_step(m.get(), d.get());
  mju_user_warning = saved;
  EXPECT_EQ(g_warning_calls, 1);
  EXPECT_EQ(firstWarningIndex(d.get()), mjWARN_BADQPOS);
  const std::string w = firstWarning(d.get());
  EXPECT_EQ(w.rfind("mjWARN_BADQPOS: bad number in qpos (raised 1 times", 0), 0u) << w;
  clearWarnings(d.get());
  EXPECT_EQ(firstWarningIndex(d.get()), -1);
}

}  // namespace
}  // namespace rcmsim::sim
