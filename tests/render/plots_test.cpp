#include "rcmsim/render/plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

// synthetic run: errors decay during a 2 s approach, then stay small for 8 s
void makeErrors(std::vector<double>& t, std::vector<double>& rcm, std::vector<double>& path) {
  for (int i = 0; i <= 10000; ++i) {
    const double ti = 1e-3 * i;
    t.push_back(ti);
    rcm.push_back(ti < 2.0 ? 2e-3 * std::exp(-3.0 * ti) : 1e-6 + 5e-7 * std::sin(7.0 * ti));
    path.push_back(ti < 2.0 ? 5e-3 * std::exp(-2.0 * ti) : 2.6e-5 * (1.0 + std::sin(3.0 * ti)));
  }
}

std::string outDir() {
  const char* dump = std::getenv("RCMSIM_RENDER_DUMP");
  return dump ? dump : test::makeTempDir();
}

TEST(PlotsTest, ErrorPlotHasTheSizeAndBothCurveColours) {
  std::vector<double> t, rcm, path;
  makeErrors(t, rcm, path);
  for (bool log_y : {false, true}) {
    const std::string png = outDir() + (log_y ? "/errors_log.png" : "/errors.png");
    PlotOptions opt;
    opt.log_y = log_y;
    writeErrorPlot(png, t, rcm, path, 2.0, opt);
    unsigned w = 0, h = 0;
    const auto rgb = test::readPng(png, w, h);
    EXPECT_EQ(w, 1000u);
    EXPECT_EQ(h, 500u);
    EXPECT_GT(test::pixelVariance(rgb), 100.0);
    EXPECT_GT(test::countDominant(rgb, 0), 200) << "red RCM curve missing";
    EXPECT_GT(test::countDominant(rgb, 2), 200) << "blue path curve missing";
    EXPECT_GT(test::countNear(rgb, 255, 255, 255, 2), 100000) << "white background missing";
  }
}

TEST(PlotsTest, PathPlotHasTheSizeAndBothCurveColours) {
  auto ref = test::testPath(500);
  std::vector<Eigen::Vector3d> tip;
  for (const auto& p : ref) tip.push_back(p + Eigen::Vector3d(0.002, -0.001, 0.001));
  const std::string png = outDir() + "/path.png";
  writePathPlot(png, ref, tip, Eigen::Vector3d(0.55, 0.0, 0.25));
  unsigned w = 0, h = 0;
  const auto rgb = test::readPng(png, w, h);
  EXPECT_EQ(w, 1000u);
  EXPECT_EQ(h, 500u);
  EXPECT_GT(test::countDominant(rgb, 2), 300) << "blue reference missing";
  EXPECT_GT(test::countNear(rgb, 0, 0, 0, 40), 300) << "black tip trajectory missing";
}

TEST(PlotsTest, BadInputGivesOneLineErrors) {
  const std::string png = test::makeTempDir() + "/bad.png";
  std::vector<double> t{0, 1, 2}, e{0, 0, 0}, short_e{0, 0};
  EXPECT_THROW(writeErrorPlot(png, t, short_e, e, 1.0), RenderError);
  EXPECT_THROW(writeErrorPlot(png, {}, {}, {}, 1.0), RenderError);
  std::vector<double> nan_e{0, std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_THROW(writeErrorPlot(png, t, nan_e, e, 1.0), RenderError);
  EXPECT_THROW(writePathPlot(png, {}, {{0, 0, 0}}), RenderError);
  try {
    writeErrorPlot("/nonexistent-rcmsim-dir/errors.png", t, e, e, 1.0);
    FAIL() << "expected RenderError";
  } catch (const RenderError& err) {
    EXPECT_NE(std::string(err.what()).find("/nonexistent-rcmsim-dir/errors.png"),
              std::string::npos);
    EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace rcmsim::render
