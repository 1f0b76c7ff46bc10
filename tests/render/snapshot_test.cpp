#include "rcmsim/render/snapshot.hpp"

#include <gtest/gtest.h>

#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

TEST(SnapshotTest, WritesAPngOfTheRequestedSizeShowingTheScene) {
  auto m = test::loadXml(test::kTestXml);
  ASSERT_TRUE(m);
  test::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  SceneDecor decor;
  decor.setReferencePath(test::testPath());
  OverlayState overlay;
  overlay.t_s = 0.5;
  overlay.phase = "approach";
  const std::string png = test::makeTempDir() + "/snap.png";
  renderSnapshot(m.get(), d.get(), CameraSpec::free({0.55, 0.0, 0.25}, 1.0, 90.0, -30.0), &overlay,
                 320, 240, png, &decor);
  unsigned w = 0, h = 0;
  const auto rgb = test::readPng(png, w, h);
  EXPECT_EQ(w, 320u);
  EXPECT_EQ(h, 240u);
  EXPECT_GT(test::pixelVariance(rgb), 200.0);
  EXPECT_GT(test::countDominant(rgb, 0), 30);
  EXPECT_GT(test::countDominant(rgb, 1), 30);
  EXPECT_THROW(renderSnapshot(m.get(), d.get(), CameraSpec::named("x"), nullptr, 320, 240, png),
               RenderError);
}

}  // namespace
}  // namespace rcmsim::render
