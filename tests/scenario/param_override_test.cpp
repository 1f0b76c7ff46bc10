#include "rcmsim/scenario/param_override.hpp"

#include <gtest/gtest.h>

#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

TEST(ScenarioParamOverride, SplitsAtTheFirstEqualsSign) {
  const ParamOverride a = parseParamOverride("control.beta=-5");
  EXPECT_EQ(a.key, "control.beta");
  EXPECT_EQ(a.value, "-5");
  const ParamOverride b = parseParamOverride("  trocar.normal = [0, 0, 1] ");
  EXPECT_EQ(b.key, "trocar.normal");
  EXPECT_EQ(b.value, "[0, 0, 1]");
  const ParamOverride c = parseParamOverride("name=a=b");
  EXPECT_EQ(c.key, "name");
  EXPECT_EQ(c.value, "a=b");
}

TEST(ScenarioParamOverride, RejectsMissingEqualsOrKey) {
  EXPECT_THROW(parseParamOverride("control.beta"), ScenarioError);
  EXPECT_THROW(parseParamOverride("=5"), ScenarioError);
  try {
    parseParamOverride("nothing");
    FAIL() << "expected ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "--param");
    EXPECT_NE(std::string(e.what()).find("key=value"), std::string::npos);
  }
}

}  // namespace
}  // namespace rcmsim::scenario
