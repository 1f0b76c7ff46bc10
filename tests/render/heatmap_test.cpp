#include "rcmsim/render/heatmap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "rcmsim/render/render_error.hpp"
#include "render_test_util.hpp"

namespace rcmsim::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string outDir() {
  const char* dump = std::getenv("RCMSIM_RENDER_DUMP");
  return dump ? dump : test::makeTempDir();
}

// expected colours, written down independently of the colour table: the minimum is dark
// purple (about 68, 1, 84), the maximum yellow (about 253, 231, 37), missing points grey 153
bool isLow(const unsigned char* p) {
  return p[0] >= 45 && p[0] <= 95 && p[1] <= 30 && p[2] >= 60 && p[2] <= 115;
}
bool isHigh(const unsigned char* p) { return p[0] >= 230 && p[1] >= 205 && p[2] <= 70; }
bool isGrey(const unsigned char* p) {
  return std::abs(p[0] - 153) <= 3 && std::abs(p[1] - 153) <= 3 && std::abs(p[2] - 153) <= 3;
}

// bounding box (image rows top first) and count of the pixels matching a predicate
struct Box {
  long count{0};
  unsigned x0{~0u}, x1{0}, y0{~0u}, y1{0};
  double cx() const { return 0.5 * (x0 + x1); }
  double cy() const { return 0.5 * (y0 + y1); }
};
template <typename Pred>
Box findPixels(const std::vector<unsigned char>& rgb, unsigned w, unsigned h, Pred pred) {
  Box b;
  for (unsigned y = 0; y < h; ++y) {
    for (unsigned x = 0; x < w; ++x) {
      if (!pred(&rgb[3 * (static_cast<std::size_t>(y) * w + x)])) continue;
      ++b.count;
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y);
      b.y1 = std::max(b.y1, y);
    }
  }
  return b;
}

// 3 columns x 2 rows: minimum bottom left, maximum top right, missing bottom right
HeatmapData sixCells() {
  HeatmapData d;
  d.x = {-20.0, -10.0, -1.0};
  d.y = {0.001, 0.01};
  d.values = {0.0, 1.0, kNaN,  // row 0 (bottom)
              2.0, 3.0, 5.0};  // row 1 (top)
  d.x_label = "control.beta [1/s]";
  d.y_label = "control.v_tissue [m/s]";
  d.title = "path error std";
  d.unit = "um";
  return d;
}

TEST(HeatmapTest, MinimumMaximumAndMissingCellsHaveTheirColoursInTheirPlaces) {
  const std::string png = outDir() + "/heatmap_cells.png";
  HeatmapOptions opt;
  opt.width = 600;
  opt.height = 400;
  opt.colorbar = false;
  opt.cell_values = false;
  writeHeatmap(png, sixCells(), opt);
  unsigned w = 0, h = 0;
  const auto rgb = test::readPng(png, w, h);
  ASSERT_EQ(w, 600u);
  ASSERT_EQ(h, 400u);
  const Box low = findPixels(rgb, w, h, isLow);
  const Box high = findPixels(rgb, w, h, isHigh);
  const Box grey = findPixels(rgb, w, h, isGrey);
  // each cell is about a sixth of the plot area
  EXPECT_GT(low.count, 5000);
  EXPECT_GT(high.count, 5000);
  EXPECT_GT(grey.count, 5000);
  // minimum: left column, bottom row; maximum: right column, top row; missing: below maximum
  EXPECT_LT(low.x1, grey.x0);
  EXPECT_LT(high.y1, low.y0);
  EXPECT_LT(high.y1, grey.y0);
  EXPECT_NEAR(grey.cx(), high.cx(), 3.0);
  EXPECT_NEAR(grey.cy(), low.cy(), 3.0);
  // a cell is a filled block: its box holds (almost) only its colour
  const double low_area = (low.x1 - low.x0 + 1.0) * (low.y1 - low.y0 + 1.0);
  EXPECT_GT(low.count / low_area, 0.99);
}

TEST(HeatmapTest, DefaultPictureHasColourBarTextAndTheRequestedSize) {
  const std::string png = outDir() + "/heatmap_default.png";
  writeHeatmap(png, sixCells());
  unsigned w = 0, h = 0;
  const auto rgb = test::readPng(png, w, h);
  ASSERT_EQ(w, 1000u);
  ASSERT_EQ(h, 800u);
  EXPECT_GT(test::pixelVariance(rgb), 1000.0) << "blank picture";
  const Box low = findPixels(rgb, w, h, isLow);
  const Box high = findPixels(rgb, w, h, isHigh);
  EXPECT_GT(findPixels(rgb, w, h, isGrey).count, 5000);
  // the colour bar repeats both end colours in one column right of the cells (without it, the
  // minimum stays in the left third)
  EXPECT_NEAR(low.x1, high.x1, 3.0);
  EXPECT_GT(low.x1, 3 * w / 4);
  EXPECT_GT(test::countNear(rgb, 0, 0, 0, 30), 2000) << "no text or frame";
  EXPECT_GT(test::countNear(rgb, 255, 255, 255, 2), 100000) << "no white margins";
}

TEST(HeatmapTest, LogScaleSpreadsDecadesOverTheColourMap) {
  HeatmapData d;
  d.x = {1, 2, 3};
  d.y = {1};
  d.values = {1e-3, 1.0, 1e3};
  HeatmapOptions opt;
  opt.width = 600;
  opt.height = 300;
  opt.colorbar = false;
  opt.cell_values = false;
  long low_count[2] = {0, 0};
  for (int log = 0; log < 2; ++log) {
    opt.log_scale = log == 1;
    const std::string png = outDir() + (log ? "/heatmap_log.png" : "/heatmap_lin.png");
    writeHeatmap(png, d, opt);
    unsigned w = 0, h = 0;
    const auto rgb = test::readPng(png, w, h);
    low_count[log] = findPixels(rgb, w, h, isLow).count;
    EXPECT_GT(findPixels(rgb, w, h, isHigh).count, 5000);
  }
  // linear: 1e-3 and 1 both look like the minimum; log: only 1e-3 does
  EXPECT_GT(low_count[0], 1.7 * low_count[1]);
  EXPECT_GT(low_count[1], 5000);
}

TEST(HeatmapTest, ColourMapRunsFromDarkToLightMonotonically) {
  float rgb[3];
  double previous = -1.0;
  for (int k = 0; k <= 100; ++k) {
    heatmapColor(k / 100.0, rgb);
    const double luminance = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    EXPECT_GT(luminance, previous) << "t = " << k / 100.0;
    previous = luminance;
  }
  heatmapColor(-1.0, rgb);
  EXPECT_LT(rgb[1], 0.05f);
  heatmapColor(2.0, rgb);
  EXPECT_GT(rgb[0], 0.9f);
}

TEST(HeatmapTest, ManyCellsAndAllMissingStillDraw) {
  HeatmapData d;
  for (int i = 0; i < 41; ++i) d.x.push_back(-20.0 + i);
  for (int j = 0; j < 30; ++j) d.y.push_back(std::pow(10.0, -3.0 + 0.1 * j));
  for (int j = 0; j < 30; ++j) {
    for (int i = 0; i < 41; ++i) d.values.push_back(i == j ? kNaN : 0.5 * i + j);
  }
  const std::string dir = outDir();
  writeHeatmap(dir + "/heatmap_many.png", d);
  unsigned w = 0, h = 0;
  const auto rgb = test::readPng(dir + "/heatmap_many.png", w, h);
  EXPECT_GT(findPixels(rgb, w, h, isGrey).count, 30 * 50);
  d.values.assign(d.values.size(), kNaN);
  writeHeatmap(dir + "/heatmap_all_missing.png", d);
  const auto grey = test::readPng(dir + "/heatmap_all_missing.png", w, h);
  EXPECT_GT(findPixels(grey, w, h, isGrey).count, 200000);
}

void expectOneLineError(const HeatmapData& d, const HeatmapOptions& o, const std::string& part,
                        const std::string& png = "/tmp/rcmsim_heatmap_never_written.png") {
  try {
    writeHeatmap(png, d, o);
    ADD_FAILURE() << "expected RenderError containing '" << part << "'";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(part), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(HeatmapTest, BadInputGivesOneLineErrors) {
  HeatmapData d = sixCells();
  d.values.pop_back();
  expectOneLineError(d, {}, "expected 6 values");
  d = sixCells();
  d.x.clear();
  expectOneLineError(d, {}, "empty axis");
  d = sixCells();
  d.x_text = {"a", "b"};
  expectOneLineError(d, {}, "x tick texts");
  d = sixCells();
  d.values[1] = std::numeric_limits<double>::infinity();
  expectOneLineError(d, {}, "finite");
  d = sixCells();
  HeatmapOptions log;
  log.log_scale = true;
  expectOneLineError(d, log, "> 0");  // the minimum is 0
  HeatmapOptions tiny;
  tiny.width = 100;
  expectOneLineError(sixCells(), tiny, "heatmap size");
  expectOneLineError(sixCells(), {}, "/nonexistent-rcmsim-dir/h.png",
                     "/nonexistent-rcmsim-dir/h.png");
}

}  // namespace
}  // namespace rcmsim::render
