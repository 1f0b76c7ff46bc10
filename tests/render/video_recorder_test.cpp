#include "rcmsim/render/video_recorder.hpp"

#include <gtest/gtest.h>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

VideoConfig smallConfig() {
  VideoConfig c;
  c.width = 160;
  c.height = 120;
  c.fps = 30.0;
  c.overlay_text = false;  // the text would cover most of a 160x120 frame
  c.live_plot = false;
  return c;
}

class VideoRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = test::loadXml(test::kTestXml);
    ASSERT_TRUE(m_);
    d_.reset(mj_makeData(m_.get()));
    dir_ = test::makeTempDir();
  }
  // simulates duration_s with mj_step and feeds the recorder every `every` steps
  void run(VideoRecorder& rec, double duration_s, int every) {
    OverlayState overlay;
    overlay.phase = "approach";
    rec.update(d_->time, d_.get(), overlay);  // the initial state at t = 0
    while (d_->time < duration_s - 1e-9) {
      for (int i = 0; i < every; ++i) mj_step(m_.get(), d_.get());
      overlay.t_s = d_->time;
      overlay.rcm_error_m = 1e-5 * d_->time;
      overlay.path_error_m = 2e-5;
      overlay.p_WT = Eigen::Vector3d(d_->xpos[3 * 1], d_->xpos[3 * 1 + 1], d_->xpos[3 * 1 + 2]);
      rec.update(d_->time, d_.get(), overlay);
    }
  }
  test::ModelPtr m_;
  test::DataPtr d_;
  std::string dir_;
};

TEST_F(VideoRecorderTest, TwoSecondVideoHasDurationTimesFpsFramesAndShowsTheScene) {
  const std::string path = dir_ + "/video.mp4";
  {
    VideoRecorder rec(m_.get(), smallConfig(), path);
    rec.setReferencePath(test::testPath());
    rec.setIncisionPoint(Eigen::Vector3d(0.55, 0.0, 0.25));
    run(rec, 2.0, 1);  // every 2 ms control step
    rec.finish();
    EXPECT_EQ(rec.frameCount(), rec.renderedFrameCount());
  }
  const auto probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.width, 160);
  EXPECT_EQ(probe.height, 120);
  // frames at t = 0, 1/30, ..., 2 s: exactly 2 * 30 + 1
  EXPECT_EQ(probe.frames, 2 * 30 + 1);
  const auto frame = test::decodeFrame(path, 30);
  ASSERT_EQ(frame.size(), static_cast<std::size_t>(3 * 160 * 120));
  EXPECT_GT(test::pixelVariance(frame), 200.0);
  EXPECT_GT(test::countDominant(frame, 0), 30) << "red box missing";
  EXPECT_GT(test::countDominant(frame, 1, 40, 90), 15) << "green reference path missing";
}

TEST_F(VideoRecorderTest, CoarseControlStepsRepeatFramesToKeepSimulatedTime) {
  // 0.1 s steps (the paper's sample time) against 30 frames/s: 3 frames per step
  const std::string path = dir_ + "/coarse.mp4";
  VideoRecorder rec(m_.get(), smallConfig(), path);
  run(rec, 2.0, 50);
  rec.finish();
  EXPECT_LT(rec.renderedFrameCount(), 25);
  const auto probe = test::probeVideo(path);
  // frames at t = 0, 1/30, ..., 2 s: exactly 2 * 30 + 1
  EXPECT_EQ(probe.frames, 2 * 30 + 1);
}

TEST_F(VideoRecorderTest, AbortedRunStillLeavesAPlayableVideo) {
  const std::string path = dir_ + "/aborted.mp4";
  long queued = 0;
  try {
    VideoRecorder rec(m_.get(), smallConfig(), path);
    run(rec, 0.5, 1);
    queued = rec.frameCount();
    throw std::runtime_error("controller diverged");
  } catch (const std::runtime_error&) {
  }
  const auto probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.frames, queued);
  EXPECT_NEAR(static_cast<double>(queued), 0.5 * 30.0 + 1.0, 1.0);
}

TEST_F(VideoRecorderTest, SideBySideAndOverlaysRenderAt320x240) {
  VideoConfig c = smallConfig();
  c.width = 320;
  c.height = 240;
  c.side_by_side = true;
  c.overlay_text = true;
  c.live_plot = true;
  const std::string path = dir_ + "/side.mp4";
  VideoRecorder rec(m_.get(), c, path);
  rec.setReferencePath(test::testPath());
  run(rec, 0.5, 1);
  rec.finish();
  const auto probe = test::probeVideo(path);
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.frames, 15 + 1);  // t = 0 ... 0.5 s at 30 fps
}

TEST_F(VideoRecorderTest, BadInputIsRejectedBeforeFfmpegStarts) {
  VideoConfig c = smallConfig();
  c.camera = CameraSpec::named("nope");
  EXPECT_THROW(VideoRecorder(m_.get(), c, dir_ + "/x.mp4"), RenderError);
  c = smallConfig();
  c.width = 163;
  EXPECT_THROW(VideoRecorder(m_.get(), c, dir_ + "/x.mp4"), RenderError);
}

}  // namespace
}  // namespace rcmsim::render
