#include "rcmsim/render/video_encoder.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

constexpr int kW = 160;  // px
constexpr int kH = 120;  // px

// bottom-up frame: lower half red, upper half blue, a moving white column
void fillFrame(unsigned char* rgb, int k) {
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      unsigned char* p = rgb + 3 * (y * kW + x);
      const bool lower = y < kH / 2;  // first rows are the bottom of the image
      p[0] = lower ? 220 : 20;
      p[1] = 20;
      p[2] = lower ? 20 : 220;
      if (x == (2 * k) % kW) p[0] = p[1] = p[2] = 255;
    }
  }
}

TEST(VideoEncoderTest, WritesH264Yuv420pWithEveryFrameUpright) {
  const std::string path = test::makeTempDir() + "/enc.mp4";
  EncoderSettings s;
  s.width = kW;
  s.height = kH;
  s.fps = 30.0;
  VideoEncoder enc(path, s);
  for (int k = 0; k < 45; ++k) {
    fillFrame(enc.acquireFrame(), k);
    enc.commitFrame(k == 44 ? 15 : 1);  // the last frame shown 15 times
  }
  enc.finish();
  EXPECT_EQ(enc.framesWritten(), 59);
  const auto probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pix_fmt, "yuv420p");
  EXPECT_EQ(probe.width, kW);
  EXPECT_EQ(probe.height, kH);
  EXPECT_EQ(probe.frames, 59);
  // decoded top-down: blue at the top, red at the bottom
  const auto frame = test::decodeFrame(path, 10);
  ASSERT_EQ(frame.size(), static_cast<std::size_t>(3 * kW * kH));
  const unsigned char* top = &frame[3 * (5 * kW + 80)];
  const unsigned char* bottom = &frame[3 * ((kH - 5) * kW + 80)];
  EXPECT_GT(top[2], 150);
  EXPECT_LT(top[0], 80);
  EXPECT_GT(bottom[0], 150);
  EXPECT_LT(bottom[2], 80);
}

TEST(VideoEncoderTest, DestructorWithoutFinishStillLeavesAPlayableVideo) {
  const std::string path = test::makeTempDir() + "/abort.mp4";
  EncoderSettings s;
  s.width = kW;
  s.height = kH;
  try {
    VideoEncoder enc(path, s);
    for (int k = 0; k < 20; ++k) {
      fillFrame(enc.acquireFrame(), k);
      enc.commitFrame();
    }
    throw std::runtime_error("simulated abort");
  } catch (const std::runtime_error&) {
  }
  const auto probe = test::probeVideo(path);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.frames, 20);
}

TEST(VideoEncoderTest, FfmpegFailureIsReported) {
  // ffmpeg cannot create a file in a missing folder and exits with an error status
  EncoderSettings s;
  s.width = kW;
  s.height = kH;
  VideoEncoder enc("/nonexistent-rcmsim-dir/x.mp4", s);
  bool thrown = false;
  try {
    for (int k = 0; k < 200; ++k) {
      fillFrame(enc.acquireFrame(), k);
      enc.commitFrame();
    }
    enc.finish();
  } catch (const RenderError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
}

TEST(VideoEncoderTest, BadSettingsAreRejected) {
  EncoderSettings s;
  s.width = 161;
  EXPECT_THROW(VideoEncoder("/tmp/x.mp4", s), RenderError);
  s = EncoderSettings{};
  s.ffmpeg = "rcmsim-no-such-ffmpeg";
  EXPECT_THROW(VideoEncoder("/tmp/x.mp4", s), RenderError);
}

}  // namespace
}  // namespace rcmsim::render
