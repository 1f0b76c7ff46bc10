// The gnuplot figures: each one is drawn from known data, and its PNG, SVG and script checked.
#include <gtest/gtest.h>
#include <lodepng.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcmsim/plot/heatmap_figure.hpp"
#include "rcmsim/plot/run_figures.hpp"

namespace rcmsim::plot {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Image {
  unsigned width{0}, height{0};
  std::vector<unsigned char> rgba;
  // pixels within 40 of the colour (r, g, b) in every channel
  long count(int r, int g, int b) const {
    long n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
      n += std::abs(rgba[i] - r) < 40 && std::abs(rgba[i + 1] - g) < 40 && std::abs(rgba[i + 2] - b) < 40;
    }
    return n;
  }
};

Image load(const fs::path& p) {
  Image im;
  EXPECT_EQ(lodepng::decode(im.rgba, im.width, im.height, p.string()), 0u) << p;
  return im;
}

class Figures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rcmsim_plot_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // a run: 2 s of approach (|TR| from 50 mm down), then 3 s of insertion with um errors
  static RunSeries run() {
    RunSeries r;
    for (int k = 0; k <= 5000; ++k) {
      const double t = k * 1e-3;
      r.t_s.push_back(t);
      const bool ins = t >= 2.0;
      r.rcm_error_m.push_back(ins ? 2e-6 * (1.0 + std::sin(3.0 * t)) : 1e-3 * std::exp(-3.0 * t));
      r.task_error_m.push_back(ins ? 5e-6 * (1.5 + std::cos(2.0 * t)) : 0.05 * (1.0 - t / 2.0) + 1e-4);
      r.trocar_force_n.push_back(ins ? 0.1 * (t - 2.0) : 0.0);
      r.trocar_displacement_m.push_back(ins ? 1e-5 * (t - 2.0) : 0.0);
      r.p_WT.emplace_back(0.55 + (ins ? 0.003 * std::sin(t - 2.0) : 0.0), 0.0,
                          0.25 + (ins ? -0.01 * (t - 2.0) : 0.05 * (1.0 - t / 2.0)));
    }
    r.t_switch_s = 2.0;
    return r;
  }
  fs::path dir_;
};

TEST_F(Figures, ErrorFigureDrawsBothPanelsAsPngSvgAndARerunnableScript) {
  const RunSeries r = run();
  writeErrorFigure(dir_.string(), r);
  const Image im = load(dir_ / "errors.png");
  EXPECT_EQ(im.width, 1200u);
  EXPECT_EQ(im.height, 500u);
  EXPECT_GT(im.count(0xc8, 0x1e, 0x1e), 500);  // the RCM curve (red)
  EXPECT_GT(im.count(0x1f, 0x4f, 0xd8), 500);  // the task error (blue)
  const std::string svg = readFile(dir_ / "errors.svg");
  for (const char* s : {"(a) whole run", "(b) insertion phase", "RCM error", "approach | insertion", "time [s]"}) {
    EXPECT_NE(svg.find(s), std::string::npos) << s;
  }
  // the script is self-contained: run again by hand it writes the same figure
  const std::string gp = readFile(dir_ / "errors.gp");
  EXPECT_NE(gp.find("$all << EOD"), std::string::npos);
  fs::remove(dir_ / "errors.png");
  const std::string cmd = "cd '" + dir_.string() + "' && gnuplot errors.gp 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(load(dir_ / "errors.png").width, 1200u);
  EXPECT_FALSE(fs::exists(dir_ / "errors.gp.log"));
}

TEST_F(Figures, AFolderGivenRelativeToTheWorkingDirectoryWorks) {
  // rcmsim run's default --out is runs/<name>: a relative folder
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  fs::create_directories("runs/default");
  try {
    writeErrorFigure("runs/default", run());
  } catch (const PlotError& e) {
    fs::current_path(cwd);
    FAIL() << e.what();
  }
  fs::current_path(cwd);
  EXPECT_EQ(load(dir_ / "runs/default/errors.png").width, 1200u);
  EXPECT_FALSE(fs::exists(dir_ / "runs/default/errors.gp.log"));
}

TEST_F(Figures, ErrorFigureValuesAreMicrometresOnALogAxis) {
  RunSeries r = run();
  writeErrorFigure(dir_.string(), r);
  const std::string gp = readFile(dir_ / "errors.gp");
  // the first insertion sample: RCM 2e-6 (1 + sin 6) m in um, 9 digits
  char expected[64];
  std::snprintf(expected, sizeof expected, "2 %.9g %.9g", 2.0 * (1.0 + std::sin(6.0)), 5.0 * (1.5 + std::cos(4.0)));
  EXPECT_NE(gp.find(expected), std::string::npos) << expected;
  EXPECT_NE(gp.find("set logscale y"), std::string::npos);
  // a zero error is floored to 1 nm (1e-3 um), drawable on the log axis
  r.rcm_error_m[2500] = 0.0;
  writeErrorFigure(dir_.string(), r);
  EXPECT_NE(readFile(dir_ / "errors.gp").find(" 0.001 "), std::string::npos);
}

TEST_F(Figures, PathFigureHasEqualScalesAnd3D) {
  const RunSeries r = run();
  const std::vector<Eigen::Vector3d> ref = {{0.55, 0.0, 0.25}, {0.55, 0.0, 0.24}, {0.553, 0.0, 0.22}};
  writePathFigure(dir_.string(), ref, r, Eigen::Vector3d(0.55, 0.0, 0.25));
  const Image im = load(dir_ / "path.png");
  EXPECT_EQ(im.width, 1500u);
  const std::string gp = readFile(dir_ / "path.gp");
  EXPECT_NE(gp.find("set size ratio -1"), std::string::npos);
  EXPECT_NE(gp.find("set view equal xyz"), std::string::npos);
  EXPECT_NE(gp.find("splot $ref"), std::string::npos);
  // the reference's second point, in mm from the incision
  EXPECT_NE(gp.find("\n0 0 -10\n"), std::string::npos);
  EXPECT_GT(im.count(0x9c, 0xc2, 0xff), 300);  // the reference (light blue, under the tip)
}

TEST_F(Figures, ForceFigureNeedsAMeasuredForce) {
  RunSeries r = run();
  writeForceFigure(dir_.string(), r);
  EXPECT_EQ(load(dir_ / "force.png").height, 600u);
  EXPECT_NE(readFile(dir_ / "force.svg").find("force [N]"), std::string::npos);
  for (auto& f : r.trocar_force_n) f = std::nan("");
  EXPECT_THROW(writeForceFigure(dir_.string(), r), PlotError);
}

TEST_F(Figures, CompareFigureHasOneCurvePerRun) {
  const RunSeries a = run();
  RunSeries b = run();
  for (auto& e : b.rcm_error_m) e *= 10.0;
  writeCompareFigure(dir_.string(), {{"task_priority", &a}, {"weighted", &b}});
  const std::string svg = readFile(dir_ / "compare_errors.svg");
  EXPECT_NE(svg.find("task_priority"), std::string::npos);
  EXPECT_NE(svg.find("weighted"), std::string::npos);
  const Image im = load(dir_ / "compare_errors.png");
  EXPECT_GT(im.count(0xc8, 0x1e, 0x1e), 300);
  EXPECT_GT(im.count(0x1f, 0x4f, 0xd8), 300);
}

TEST_F(Figures, BadInputsAreRefusedWithOneLine) {
  RunSeries r = run();
  r.rcm_error_m.pop_back();
  EXPECT_THROW(writeErrorFigure(dir_.string(), r), PlotError);
  r = run();
  r.task_error_m[10] = std::nan("");
  try {
    writeErrorFigure(dir_.string(), r);
    FAIL() << "a NaN sample was drawn";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 10 is not finite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writeErrorFigure(dir_.string(), run(), "errors", {100, 100}), PlotError);
}

TEST_F(Figures, AMissingGnuplotIsNamedWithItsPackage) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    findGnuplot();
    FAIL() << "gnuplot found in /nonexistent";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
}

TEST_F(Figures, AHeatmapSaysFailedOnlyOfPointsThatFailed) {
  // a kinematic sweep plotted on a trocar column: the points ran, the metric has no value
  HeatmapData d;
  d.x = {1, 2};
  d.y = {10};
  d.values = {std::nan(""), std::nan("")};
  d.failed = {false, false};
  d.x_label = "control.lambda";
  d.y_label = "control.beta";
  d.title = "trocar_force_max_n [N]";
  d.unit = "N";
  writeHeatmapFigure(dir_.string(), "none", d);
  std::string gp = readFile(dir_ / "none.gp");
  EXPECT_NE(gp.find("(no point has a value of it)\" noenhanced"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("every point failed"), std::string::npos);
  // one failed, one ran: both said
  d.failed = {true, false};
  writeHeatmapFigure(dir_.string(), "mixed", d);
  gp = readFile(dir_ / "mixed.gp");
  EXPECT_NE(gp.find("(1 points failed, 1 have no value of it)"), std::string::npos) << gp;
  // with values: the cells are labelled each by what they are
  d.values = {std::nan(""), 3.0};
  d.x = {1, 2, 3};
  d.values = {std::nan(""), std::nan(""), 3.0};
  d.failed = {true, false, false};
  writeHeatmapFigure(dir_.string(), "cells", d);
  const std::string svg = readFile(dir_ / "cells.svg");
  EXPECT_NE(svg.find("failed"), std::string::npos);
  EXPECT_NE(svg.find("n/a"), std::string::npos);
  // every label is drawn as written: no gnuplot subscripts from the underscores
  EXPECT_NE(svg.find("trocar_force_max_n"), std::string::npos);
}

TEST_F(Figures, HeatmapDrawsEveryCellAndGreyFailedPoints) {
  HeatmapData d;
  d.x = {1, 2, 3};
  d.y = {10, 20};
  d.values = {1, 2, 3, 4, std::nan(""), 6};
  d.x_label = "control.lambda [1/s]";
  d.y_label = "control.beta [1/s]";
  d.title = "rcm_error_max_m [um]";
  d.unit = "um";
  writeHeatmapFigure(dir_.string(), "heat", d);
  const Image im = load(dir_ / "heat.png");
  EXPECT_EQ(im.width, 1000u);
  EXPECT_GT(im.count(0x9a, 0x9a, 0x9a), 1000);  // the failed cell
  EXPECT_GT(im.count(0x44, 0x01, 0x54), 1000);  // the minimum's dark purple
  EXPECT_GT(im.count(0xfd, 0xe7, 0x25), 1000);  // the maximum's yellow
  const std::string svg = readFile(dir_ / "heat.svg");
  EXPECT_NE(svg.find("failed"), std::string::npos);
  EXPECT_NE(svg.find("control.lambda [1/s]"), std::string::npos);
  d.values[0] = 0.0;
  HeatmapOptions log;
  log.log_scale = true;
  EXPECT_THROW(writeHeatmapFigure(dir_.string(), "heat", d, log), PlotError);
  d.values.pop_back();
  EXPECT_THROW(writeHeatmapFigure(dir_.string(), "heat", d), PlotError);
}

TEST(Thinning, KeepsEveryBucketsPeak) {
  std::vector<double> y(1000, 1.0);
  y[537] = 9.0;
  const auto kept = thinKeepingPeaks(y, 0, y.size(), 100);
  EXPECT_EQ(kept.size(), 100u);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 537u), kept.end());
}

}  // namespace
}  // namespace rcmsim::plot
