#include "rcmsim/render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/png_writer.hpp"
#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

using test::countDominant;
using test::countYellow;

constexpr int kW = 160;  // px
constexpr int kH = 120;  // px

// top-down copy of a bottom-up frame, so that the colour helpers see an ordinary image
std::vector<unsigned char> flip(const std::vector<unsigned char>& rgb, int w, int h) {
  std::vector<unsigned char> out(rgb.size());
  for (int y = 0; y < h; ++y) {
    std::copy_n(rgb.begin() + 3L * w * (h - 1 - y), 3L * w, out.begin() + 3L * w * y);
  }
  return out;
}

void maybeDump(const std::vector<unsigned char>& rgb, int w, int h, const char* name) {
  if (const char* dir = std::getenv("RCMSIM_RENDER_DUMP")) {
    writePngRgb(std::string(dir) + "/" + name, rgb.data(), w, h, true);
  }
}

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = test::loadXml(test::kTestXml);
    ASSERT_TRUE(m_);
    d_.reset(mj_makeData(m_.get()));
    mj_forward(m_.get(), d_.get());
    decor_.setReferencePath(test::testPath());
    decor_.setIncisionPoint(Eigen::Vector3d(0.55, 0.0, 0.25));
  }
  test::ModelPtr m_;
  test::DataPtr d_;
  SceneDecor decor_;
};

TEST_F(SceneRendererTest, FrameShowsBodiesPathAndMarkerAtSizeAboveModelOffscreenBuffer) {
  // the model's off-screen buffer (100x80) is smaller than the frame: a private copy is used
  constexpr int kW = 320;  // px, large enough for the text overlay to leave the scene visible
  constexpr int kH = 240;  // px
  ASSERT_LT(m_->vis.global.offwidth, kW);
  SceneRenderer renderer(m_.get(), kW, kH);
  FrameLayout layout;
  layout.main = CameraSpec::named("overview");
  renderer.setLayout(layout);
  std::vector<unsigned char> rgb(3 * kW * kH, 0);
  OverlayState overlay;
  overlay.t_s = 1.25;
  overlay.phase = "insertion";
  overlay.rcm_error_m = 12e-6;
  overlay.path_error_m = 3e-3;
  LiveErrorFigure figure;
  for (int i = 0; i < 5; ++i) figure.push(0.1 * i, 1e-5 * i, 2e-5 * i);
  renderer.renderFrame(d_.get(), &decor_, &overlay, &figure, rgb.data());
  maybeDump(rgb, kW, kH, "scene_overview.png");
  const auto img = flip(rgb, kW, kH);

  EXPECT_GT(test::pixelVariance(img), 200.0);
  EXPECT_GT(countDominant(img, 0), 50) << "red box not visible";
  EXPECT_GT(countDominant(img, 1), 30) << "green reference path not visible";
  EXPECT_GT(countYellow(img), 3) << "yellow incision marker not visible";
  // decor: one line per path segment plus the marker on top of the model geoms
  EXPECT_GE(renderer.lastGeomCount(), m_->ngeom + 199 + 1);
}

TEST(LiveErrorFigure, PlotsLog10MicrometresSoThatInsertionErrorsStayReadable) {
  EXPECT_FLOAT_EQ(LiveErrorFigure::plotValue(1e-6), 0.0f);     // 1 um
  EXPECT_FLOAT_EQ(LiveErrorFigure::plotValue(1e-3), 3.0f);     // 1 mm
  EXPECT_FLOAT_EQ(LiveErrorFigure::plotValue(0.15), static_cast<float>(std::log10(1.5e5)));
  EXPECT_FLOAT_EQ(LiveErrorFigure::plotValue(0.0), -3.0f);     // floored at 1 nm
  EXPECT_FLOAT_EQ(LiveErrorFigure::plotValue(std::nan("")), -3.0f);
  // the approach's 150 mm and the insertion's 4 um are 4.6 decades apart, not 37500x
  LiveErrorFigure f;
  f.push(0.0, 0.15, 0.0);
  f.push(10.0, 4e-6, 2e-6);
  EXPECT_NEAR(f.newestRcmValue(), std::log10(4.0), 1e-6);
}

TEST_F(SceneRendererTest, FrameWithoutDecorHasNoPathColour) {
  SceneRenderer renderer(m_.get(), kW, kH);
  FrameLayout layout;
  layout.main = CameraSpec::named("overview");
  renderer.setLayout(layout);
  std::vector<unsigned char> rgb(3 * kW * kH, 0);
  renderer.renderFrame(d_.get(), nullptr, nullptr, nullptr, rgb.data());
  const auto img = flip(rgb, kW, kH);
  EXPECT_EQ(countDominant(img, 1), 0);
  EXPECT_GT(countDominant(img, 0), 50);
}

TEST_F(SceneRendererTest, SideBySideRightHalfEqualsCloseupRenderedAlone) {
  constexpr int kHalf = kW / 2;
  SceneRenderer split(m_.get(), kW, kH);
  FrameLayout layout;
  layout.main = CameraSpec::named("overview");
  layout.side_by_side = true;
  layout.second = CameraSpec::named("incision");
  split.setLayout(layout);
  std::vector<unsigned char> both(3 * kW * kH, 0);
  split.renderFrame(d_.get(), &decor_, nullptr, nullptr, both.data());
  maybeDump(both, kW, kH, "scene_side_by_side.png");

  SceneRenderer alone(m_.get(), kHalf, kH);
  FrameLayout closeup;
  closeup.main = CameraSpec::named("incision");
  alone.setLayout(closeup);
  std::vector<unsigned char> right(3 * kHalf * kH, 0);
  alone.renderFrame(d_.get(), &decor_, nullptr, nullptr, right.data());

  // compare the lower two thirds (the top right holds the camera label)
  double diff_right = 0.0;
  double diff_left = 0.0;
  long n = 0;
  for (int y = 0; y < 2 * kH / 3; ++y) {  // bottom-up rows
    for (int x = 0; x < kHalf; ++x) {
      for (int c = 0; c < 3; ++c) {
        const int a = both[3 * (y * kW + kHalf + x) + c];
        const int l = both[3 * (y * kW + x) + c];
        const int b = right[3 * (y * kHalf + x) + c];
        diff_right += std::abs(a - b);
        diff_left += std::abs(l - b);
        ++n;
      }
    }
  }
  EXPECT_LT(diff_right / n, 2.0) << "right half is not the close-up view";
  EXPECT_GT(diff_left / n, 10.0) << "left half should show a different view";
}

TEST_F(SceneRendererTest, RenderingNeverChangesTheSimulation) {
  // two copies of the same state: one rendered at every step, one not; bitwise equal after
  test::DataPtr plain(mj_makeData(m_.get()));
  test::DataPtr rendered(mj_makeData(m_.get()));
  mj_resetData(m_.get(), plain.get());
  mj_resetData(m_.get(), rendered.get());
  plain->qvel[3] = rendered->qvel[3] = 0.7;   // spin the box: contacts and rotation
  plain->qvel[6] = rendered->qvel[6] = -1.3;  // swing the pendulum
  SceneRenderer renderer(m_.get(), kW, kH);
  FrameLayout layout;
  layout.main = CameraSpec::named("overview");
  layout.side_by_side = true;
  renderer.setLayout(layout);
  LiveErrorFigure figure;
  std::vector<unsigned char> rgb(3 * kW * kH, 0);
  OverlayState overlay;
  const int nq = m_->nq;
  const int nv = m_->nv;
  for (int step = 0; step < 150; ++step) {
    mj_step(m_.get(), plain.get());
    mj_step(m_.get(), rendered.get());
    // state right before and right after a render must match bit for bit
    std::vector<mjtNum> qpos(rendered->qpos, rendered->qpos + nq);
    std::vector<mjtNum> qacc(rendered->qacc, rendered->qacc + nv);
    std::vector<mjtNum> xpos(rendered->xpos, rendered->xpos + 3 * m_->nbody);
    renderer.renderFrame(rendered.get(), &decor_, &overlay, &figure, rgb.data());
    ASSERT_EQ(0, std::memcmp(qpos.data(), rendered->qpos, sizeof(mjtNum) * nq));
    ASSERT_EQ(0, std::memcmp(qacc.data(), rendered->qacc, sizeof(mjtNum) * nv));
    ASSERT_EQ(0, std::memcmp(xpos.data(), rendered->xpos, sizeof(mjtNum) * 3 * m_->nbody));
  }
  EXPECT_EQ(plain->time, rendered->time);
  EXPECT_EQ(0, std::memcmp(plain->qpos, rendered->qpos, sizeof(mjtNum) * nq));
  EXPECT_EQ(0, std::memcmp(plain->qvel, rendered->qvel, sizeof(mjtNum) * nv));
  EXPECT_EQ(0, std::memcmp(plain->qacc_warmstart, rendered->qacc_warmstart, sizeof(mjtNum) * nv));
  // the state did evolve, so the comparison above is not trivially true
  EXPECT_NE(plain->qpos[7 + 0], 0.0);
  EXPECT_GT(std::abs(plain->qpos[2] - 0.35), 1e-3);
}

TEST_F(SceneRendererTest, UnknownCameraNameIsRejectedWithTheKnownNames) {
  SceneRenderer renderer(m_.get(), kW, kH);
  FrameLayout layout;
  layout.main = CameraSpec::named("overveiw");
  try {
    renderer.setLayout(layout);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'overveiw'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("overview, incision"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST_F(SceneRendererTest, BadSizesAreRejected) {
  EXPECT_THROW(SceneRenderer(m_.get(), 0, kH), RenderError);
  EXPECT_THROW(SceneRenderer(m_.get(), kW, -2), RenderError);
  EXPECT_THROW(SceneRenderer(nullptr, kW, kH), RenderError);
}

TEST_F(SceneRendererTest, MultisamplesOptionSwitchesAntiAliasingAndIsChecked) {
  // anti-aliased edges blend object and background colours: many more distinct colours
  const auto distinctColours = [&](int samples) {
    RendererOptions opt;
    opt.multisamples = samples;
    SceneRenderer renderer(m_.get(), kW, kH, opt);
    FrameLayout layout;
    layout.main = CameraSpec::named("overview");
    layout.overlay_text = false;
    layout.live_plot = false;
    renderer.setLayout(layout);
    std::vector<unsigned char> rgb(3 * kW * kH);
    renderer.renderFrame(d_.get(), &decor_, nullptr, nullptr, rgb.data());
    std::vector<int> colours;
    for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
      colours.push_back((rgb[p] << 16) | (rgb[p + 1] << 8) | rgb[p + 2]);
    }
    std::sort(colours.begin(), colours.end());
    return std::unique(colours.begin(), colours.end()) - colours.begin();
  };
  ASSERT_EQ(m_->vis.quality.offsamples, 4);  // MuJoCo's default, the test model keeps it
  const long plain = distinctColours(0);
  const long smooth = distinctColours(4);
  EXPECT_GT(smooth, plain + plain / 5) << "distinct colours: 4 samples " << smooth << ", none "
                                       << plain;
  RendererOptions bad;
  bad.multisamples = 17;
  EXPECT_THROW(SceneRenderer(m_.get(), kW, kH, bad), RenderError);
  bad.multisamples = -2;
  EXPECT_THROW(SceneRenderer(m_.get(), kW, kH, bad), RenderError);
}

}  // namespace
}  // namespace rcmsim::render

namespace rcmsim::render {
namespace {

TEST(SceneDrawer, ItsSceneIsMadeWithoutAnyOpenGlContext) {
  // the drawer is the context-free half: a window can own the GL context and draw with it
  test::ModelPtr m = test::loadXml(test::kTestXml);
  ASSERT_TRUE(m);
  SceneDrawer drawer(m.get());
  EXPECT_GE(drawer.scene().maxgeom, 2 * (m->ngeom + m->nsite) + SceneDecor::kMaxGeoms);
  EXPECT_EQ(drawer.lastGeomCount(), 0);
  FrameLayout layout;
  layout.main = CameraSpec::named("no_such_camera");
  EXPECT_THROW(drawer.setLayout(layout), RenderError);
  EXPECT_THROW(SceneDrawer(nullptr), RenderError);
}

TEST(SceneDrawer, TheRenderersFrameFollowsItsDrawersCamera) {
  test::ModelPtr m = test::loadXml(test::kTestXml);
  ASSERT_TRUE(m);
  test::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  SceneRenderer r(m.get(), kW, kH);
  std::vector<unsigned char> a(3 * kW * kH), b(3 * kW * kH), c(3 * kW * kH);
  r.renderFrame(d.get(), nullptr, nullptr, nullptr, a.data());
  r.renderFrame(d.get(), nullptr, nullptr, nullptr, b.data());
  EXPECT_EQ(a, b);  // the same state and camera: the same pixels
  r.drawer().mainCamera().azimuth += 90.0;
  r.renderFrame(d.get(), nullptr, nullptr, nullptr, c.data());
  long differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != c[i];
  EXPECT_GT(differ, static_cast<long>(a.size() / 50));
}

}  // namespace
}  // namespace rcmsim::render
