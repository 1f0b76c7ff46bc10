#include "rcmsim/render/video_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

// the message of the RenderError thrown by f, or "" when nothing is thrown
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(VideoConfigTest, DefaultsAreValid) {
  const VideoConfig c;
  EXPECT_NO_THROW(c.validate());
}

TEST(VideoConfigTest, OddZeroAndHugeSizesAreRejectedNamingTheField) {
  VideoConfig c;
  c.width = 161;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.width: 161 must be even (H.264 yuv420p)");
  c.width = 0;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.width: 0 must be in [16, 4096] px");
  c.width = 640;
  c.height = 481;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.height: 481 must be even (H.264 yuv420p)");
  c.height = 10000;
  EXPECT_NE(errorOf([&] { c.validate(); }).find("video.height: 10000"), std::string::npos);
}

TEST(VideoConfigTest, OtherBadValuesAreRejected) {
  const VideoConfig defaults;
  VideoConfig c = defaults;
  c.fps = 0.0;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.fps: 0 must be in (0, 240] frames/s");
  c = defaults;
  c.crf = 60;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.crf: 60 must be in [0, 51]");
  c = defaults;
  c.preset = "quick";
  EXPECT_NE(errorOf([&] { c.validate(); }).find("Unknown video.preset: 'quick'"),
            std::string::npos);
  c = defaults;
  c.camera = CameraSpec::free({0, 0, 0}, -1.0, 0.0, -20.0);
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.camera.distance: -1 must be > 0 m");
  c.camera = CameraSpec::free({0, 0, 0}, 1.0, 0.0, -120.0);
  EXPECT_EQ(errorOf([&] { c.validate(); }),
            "video.camera.elevation: -120 must be in [-90, 90] deg");
  c = defaults;
  c.ring_frames = 1;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.ring_frames: 1 must be in [2, 64]");
  c = defaults;
  c.multisamples = 17;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.multisamples: 17 must be -1 (model) or in [0, 16]");
  c.multisamples = -2;
  EXPECT_EQ(errorOf([&] { c.validate(); }), "video.multisamples: -2 must be -1 (model) or in [0, 16]");
}

TEST(VideoConfigTest, FfmpegIsFoundInPathAndMissingProgramsAreReported) {
  EXPECT_NE(findExecutable("ffmpeg").find("/ffmpeg"), std::string::npos);
  EXPECT_EQ(errorOf([] { findExecutable("rcmsim-no-such-encoder"); }),
            "rcmsim-no-such-encoder not found in PATH (install ffmpeg for --video)");
  // an empty PATH hides ffmpeg
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent-dir", 1);
  const std::string msg = errorOf([] { findExecutable("ffmpeg"); });
  setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(msg, "ffmpeg not found in PATH (install ffmpeg for --video)");
}

TEST(VideoConfigTest, OutputFolderChecks) {
  const std::string dir = test::makeTempDir();
  EXPECT_NO_THROW(checkOutputDirectoryWritable(dir));
  EXPECT_NE(errorOf([&] { checkOutputDirectoryWritable(dir + "/missing"); }).find("does not exist"),
            std::string::npos);
  // /proc refuses new files even for root
  EXPECT_NE(errorOf([] { checkOutputDirectoryWritable("/proc"); }).find("not writable"),
            std::string::npos);
}

TEST(VideoConfigTest, PreflightChecksCameraNamesAgainstTheModel) {
  auto m = test::loadXml(test::kTestXml);
  ASSERT_TRUE(m);
  const std::string dir = test::makeTempDir();
  VideoConfig c;
  c.camera = CameraSpec::named("incision");
  EXPECT_NO_THROW(checkVideoPreflight(m.get(), c, dir));
  c.camera = CameraSpec::named("top");
  EXPECT_EQ(errorOf([&] { checkVideoPreflight(m.get(), c, dir); }),
            "Unknown video.camera.name: 'top' (model cameras: overview, incision)");
  c.camera = CameraSpec::named("overview");
  c.side_by_side = true;
  c.closeup_camera = CameraSpec::named("tip");
  EXPECT_NE(errorOf([&] {
              checkVideoPreflight(m.get(), c, dir);
            }).find("Unknown video.closeup_camera.name: 'tip'"),
            std::string::npos);
}

}  // namespace
}  // namespace rcmsim::render
