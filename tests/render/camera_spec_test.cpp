#include "rcmsim/render/camera_spec.hpp"

#include <gtest/gtest.h>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

TEST(CameraSpecTest, NamedCameraResolvesToTheModelCameraId) {
  auto m = test::loadXml(test::kTestXml);
  ASSERT_TRUE(m);
  mjvCamera cam;
  CameraSpec::named("incision").apply(m.get(), &cam);
  EXPECT_EQ(cam.type, mjCAMERA_FIXED);
  EXPECT_EQ(cam.fixedcamid, 1);  // second camera in the MJCF
  CameraSpec::free({0.1, 0.2, 0.3}, 2.0, 45.0, -10.0).apply(m.get(), &cam);
  EXPECT_EQ(cam.type, mjCAMERA_FREE);
  EXPECT_DOUBLE_EQ(cam.lookat[1], 0.2);
  EXPECT_DOUBLE_EQ(cam.distance, 2.0);
  EXPECT_DOUBLE_EQ(cam.elevation, -10.0);
}

TEST(CameraSpecTest, BadSpecsAreRejected) {
  EXPECT_THROW(CameraSpec::named("").validate(), RenderError);
  EXPECT_THROW(CameraSpec::free({NAN, 0, 0}, 1.0, 0.0, 0.0).validate(), RenderError);
  EXPECT_THROW(CameraSpec::free({0, 0, 0}, 0.0, 0.0, 0.0).validate(), RenderError);
  EXPECT_THROW(CameraSpec::named("overview").validateAgainst(nullptr), RenderError);
}

}  // namespace
}  // namespace rcmsim::render
