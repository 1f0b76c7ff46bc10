#include "rcmsim/render/scene_decor.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {
namespace {

// a scene that owns a plain geom array, enough for appendTo() (no model, no GL)
struct GeomBuffer {
  explicit GeomBuffer(int n) : geoms(static_cast<std::size_t>(n)) {
    mjv_defaultScene(&scn);
    scn.geoms = geoms.data();
    scn.maxgeom = n;
    scn.ngeom = 0;
  }
  std::vector<mjvGeom> geoms;
  mjvScene scn{};
};

TEST(SceneDecorTest, LongPathIsDecimatedKeepingBothEnds) {
  SceneDecor decor;
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 5001; ++i) pts.emplace_back(1e-4 * i, 0.0, 0.25);
  decor.setReferencePath(pts);
  EXPECT_EQ(decor.pathPointCount(), SceneDecor::kMaxPathSegments + 1);
  GeomBuffer buf(SceneDecor::kMaxGeoms);
  decor.setVisible(true, false, false);
  EXPECT_EQ(decor.appendTo(&buf.scn), SceneDecor::kMaxPathSegments);
  // the segments' total length is the path length, 0.5 m
  double length = 0.0;
  for (int i = 0; i < buf.scn.ngeom; ++i) {
    EXPECT_EQ(buf.geoms[i].type, mjGEOM_LINE);
    EXPECT_EQ(buf.geoms[i].category, mjCAT_DECOR);
    length += buf.geoms[i].size[2];
  }
  EXPECT_NEAR(length, 0.5, 1e-5);
}

TEST(SceneDecorTest, TraceKeepsSpacingAndTheNewestPoints) {
  std::mt19937 rng(12345);
  std::printf("seed 12345\n");
  std::uniform_real_distribution<double> jitter(-1e-5, 1e-5);
  SceneDecor decor(DecorStyle{}, 1e-3);
  // points 0.1 mm apart: only every 10th is kept
  for (int i = 0; i < 100; ++i) decor.pushTipPoint(Eigen::Vector3d(1e-4 * i, jitter(rng), 0.0));
  EXPECT_GE(decor.tracePointCount(), 9);
  EXPECT_LE(decor.tracePointCount(), 11);
  // far more points than the ring holds: the count saturates
  for (int i = 0; i < 3 * SceneDecor::kTraceCapacity; ++i) {
    decor.pushTipPoint(Eigen::Vector3d(0.01 + 2e-3 * i, 0.0, 0.0));
  }
  EXPECT_EQ(decor.tracePointCount(), SceneDecor::kTraceCapacity);
  decor.setVisible(false, true, false);
  GeomBuffer buf(SceneDecor::kMaxGeoms);
  EXPECT_EQ(decor.appendTo(&buf.scn), SceneDecor::kTraceCapacity - 1);
  // the last segment ends at the newest point, x = 0.01 + 2e-3 * (3 * capacity - 1)
  const mjvGeom& last = buf.geoms[static_cast<std::size_t>(buf.scn.ngeom - 1)];
  const double x_end = last.pos[0] + last.mat[2] * last.size[2];
  EXPECT_NEAR(x_end, 0.01 + 2e-3 * (3 * SceneDecor::kTraceCapacity - 1), 1e-4);
  decor.clearTrace();
  EXPECT_EQ(decor.tracePointCount(), 0);
}

TEST(SceneDecorTest, MarkerSitsAtTheIncisionPointAndFullScenesAreNotOverrun) {
  SceneDecor decor;
  decor.setReferencePath({{0, 0, 0}, {0.1, 0, 0}, {0.1, 0.1, 0}});
  decor.setIncisionPoint(Eigen::Vector3d(0.55, 0.0, 0.25));
  GeomBuffer big(10);
  EXPECT_EQ(decor.appendTo(&big.scn), 3);
  const mjvGeom& marker = big.geoms[2];
  EXPECT_EQ(marker.type, mjGEOM_SPHERE);
  EXPECT_FLOAT_EQ(marker.pos[0], 0.55f);
  EXPECT_FLOAT_EQ(marker.pos[2], 0.25f);
  EXPECT_FLOAT_EQ(marker.rgba[1], decor.style().incision_rgba[1]);
  GeomBuffer tiny(1);
  EXPECT_EQ(decor.appendTo(&tiny.scn), 1);
  EXPECT_EQ(tiny.scn.ngeom, 1);
}

TEST(SceneDecorTest, BadInputIsRejected) {
  SceneDecor decor;
  EXPECT_THROW(decor.setReferencePath({{0, 0, 0}, {NAN, 0, 0}}), RenderError);
  EXPECT_THROW(decor.setIncisionPoint(Eigen::Vector3d(INFINITY, 0, 0)), RenderError);
  DecorStyle style;
  style.line_width_px = 0.0;
  EXPECT_THROW(SceneDecor{style}, RenderError);
  EXPECT_THROW(SceneDecor(DecorStyle{}, -1.0), RenderError);
}

}  // namespace
}  // namespace rcmsim::render
