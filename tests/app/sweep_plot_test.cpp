// sweep.csv -> heatmap data (cells, failed points, units), and `rcmsim sweep-plot` / the
// heatmaps written after a 2-axis `rcmsim sweep`.
#include "rcmsim/app/sweep_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_test_util.hpp"

namespace rcmsim::app {
namespace {

using testing::CommandResult;
using testing::readFile;
using testing::ScratchDir;

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

// a hand-written 2 x 3 sweep, rows in grid order (beta slowest, listed decreasing):
// point 1 failed at load (status 2, empty metrics), point 3 failed an expect (status 4, drawn),
// point 4 aborted (status 3: grey although it has a value), reasons with quotes and commas
const char* kCsv =
    "# rcmsim sweep grid_points=6\n"
    "point,control.beta,control.v_tissue,status,reason,completed,path_error_std_m\n"
    "0,-1,0.001,0,,true,2.5e-05\n"
    "1,-1,0.01,2,\"control.v_tissue: 0.01 must be < 0.005 m/s, \"\"fast\"\"\",,\n"
    "2,-1,0.1,0,,true,4e-05\n"
    "3,-20,0.001,4,\"path_error_std: measured 3e-05 m > expected 2.6e-05 m, rcm ok\",true,3e-05\n"
    "4,-20,0.01,3,watchdog,false,1e-06\n"
    "5,-20,0.1,0,,true,1e-05\n";

std::string writeCsv(const ScratchDir& dir, const std::string& text) {
  const std::string path = dir / "sweep.csv";
  std::ofstream(path) << text;
  return path;
}

TEST(SweepPlot, ReadsCommentHeaderAndQuotedFields) {
  ScratchDir tmp("sweep_plot_read");
  const SweepTable t = readSweepCsv(writeCsv(tmp, kCsv));
  ASSERT_EQ(t.rows.size(), 6u);
  ASSERT_EQ(t.columns.size(), 7u);
  EXPECT_EQ(t.axes, (std::vector<std::string>{"control.beta", "control.v_tissue"}));
  EXPECT_EQ(t.rows[1][t.column("reason")], "control.v_tissue: 0.01 must be < 0.005 m/s, \"fast\"");
  EXPECT_EQ(t.rows[1][t.column("path_error_std_m")], "");
  EXPECT_EQ(t.rows[3][t.column("completed")], "true");
  EXPECT_THROW(t.column("nope"), std::runtime_error);
}

TEST(SweepPlot, CellsAreSortedFailedPointsAreNanAndExpectFailuresAreDrawn) {
  ScratchDir tmp("sweep_plot_cells");
  const SweepTable t = readSweepCsv(writeCsv(tmp, kCsv));
  const plot::HeatmapData d =
      sweepHeatmapData(t, "path_error_std_m", "control.beta", "control.v_tissue", 1e6);
  EXPECT_EQ(d.x, (std::vector<double>{-20.0, -1.0}));  // sorted, not in grid order
  EXPECT_EQ(d.y, (std::vector<double>{0.001, 0.01, 0.1}));
  EXPECT_TRUE(d.x_text.empty());
  ASSERT_EQ(d.values.size(), 6u);
  // values[j * 2 + i]: x index i (beta -20, -1), y index j (v_tissue 0.001, 0.01, 0.1), in um
  EXPECT_NEAR(d.values[0], 30.0, 1e-9);  // status 4: drawn
  EXPECT_NEAR(d.values[1], 25.0, 1e-9);
  EXPECT_TRUE(std::isnan(d.values[2]));  // status 3 (aborted)
  EXPECT_TRUE(std::isnan(d.values[3]));  // status 2 (bad input, empty metrics)
  EXPECT_NEAR(d.values[4], 10.0, 1e-9);
  EXPECT_NEAR(d.values[5], 40.0, 1e-9);
  EXPECT_EQ(d.x_label, "control.beta");

  // a grey cell says what it is: failed (status 2 or 3) or run without the metric
  EXPECT_EQ(d.failed, (std::vector<bool>{false, false, true, true, false, false}));

  // swapped axes transpose the grid
  const plot::HeatmapData s =
      sweepHeatmapData(t, "path_error_std_m", "control.v_tissue", "control.beta", 1e6);
  EXPECT_EQ(s.x, d.y);
  EXPECT_NEAR(s.values[1 * 3 + 2], 40.0, 1e-9);  // beta -1, v_tissue 0.1
}

TEST(SweepPlot, AMetricThatPointsThatRanDoNotHaveIsNotAFailure) {
  // a kinematic sweep on the trocar force: every point ran (status 0), none has the metric
  ScratchDir tmp("sweep_plot_na");
  const std::string csv = writeCsv(tmp,
                                   "# rcmsim sweep grid_points=2\n"
                                   "point,control.beta,control.lambda,status,reason,trocar_force_max_n\n"
                                   "0,-1,5,0,,\n"
                                   "1,-2,5,0,,\n");
  writeSweepHeatmap(csv, "trocar_force_max_n", tmp / "h.png", SweepPlotOptions{});
  const std::string gp = readFile(tmp / "h.gp");
  EXPECT_NE(gp.find("(no point has a value of it)"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("every point failed"), std::string::npos) << gp;
}

TEST(SweepPlot, NonNumericAxisKeepsItsOrderAndTexts) {
  ScratchDir tmp("sweep_plot_text");
  const SweepTable t = readSweepCsv(
      writeCsv(tmp,
               "point,kinematic.integration,control.beta,status,m_m\n0,pose,-1,0,1\n1,pose,-2,0,2\n"
               "2,joint,-1,0,3\n3,joint,-2,0,4\n"));
  const plot::HeatmapData d = sweepHeatmapData(t, "m_m", "kinematic.integration", "control.beta");
  EXPECT_EQ(d.x_text, (std::vector<std::string>{"pose", "joint"}));
  EXPECT_EQ(d.y, (std::vector<double>{-2.0, -1.0}));
  EXPECT_EQ(d.values, (std::vector<double>{2, 4, 1, 3}));
}

TEST(SweepPlot, RunsThatNeverInsertedHaveNoInsertionStatistics) {
  ScratchDir tmp("sweep_plot_approach");
  const SweepTable t = readSweepCsv(
      writeCsv(tmp,
               "point,a,b,status,approach_duration_s,path_progress,rcm_error_max_m,sim_time_s\n"
               "0,1,1,4,0,0,0,60\n1,1,2,0,21.5,1,2e-06,30\n"));
  const plot::HeatmapData rcm = sweepHeatmapData(t, "rcm_error_max_m", "a", "b", 1e6);
  EXPECT_TRUE(std::isnan(rcm.values[0]));
  EXPECT_NEAR(rcm.values[1], 2.0, 1e-12);
  const plot::HeatmapData time = sweepHeatmapData(t, "sim_time_s", "a", "b");
  EXPECT_EQ(time.values, (std::vector<double>{60.0, 30.0}));  // not an insertion statistic
}

TEST(SweepPlot, BadTablesGiveOneLineErrors) {
  ScratchDir tmp("sweep_plot_bad");
  EXPECT_THROW(readSweepCsv(tmp / "missing.csv"), std::runtime_error);
  EXPECT_THROW(readSweepCsv(writeCsv(tmp, "# only a comment\n")), std::runtime_error);
  EXPECT_THROW(readSweepCsv(writeCsv(tmp, "a,b\n1,2\n")), std::runtime_error);
  try {
    readSweepCsv(writeCsv(tmp, "point,k,status\n0,1,0\n1,2\n"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3: expected 3 fields, got 2"), std::string::npos)
        << e.what();
  }
  // three axes: x and y do not pick one cell
  const SweepTable t =
      readSweepCsv(writeCsv(tmp, "point,a,b,c,status,v_m\n0,1,1,1,0,1\n1,1,1,2,0,2\n"));
  EXPECT_THROW(sweepHeatmapData(t, "v_m", "a", "b"), std::runtime_error);
  const SweepTable n = readSweepCsv(writeCsv(tmp, "point,a,b,status,v_m\n0,1,1,0,abc\n"));
  EXPECT_THROW(sweepHeatmapData(n, "v_m", "a", "b"), std::runtime_error);
  EXPECT_THROW(sweepHeatmapData(n, "v_m", "a", "a"), std::runtime_error);
}

TEST(SweepPlot, MetricUnitsFollowTheColumnSuffix) {
  EXPECT_EQ(metricUnit("rcm_error_max_m").scale, 1e6);
  EXPECT_EQ(metricUnit("rcm_error_max_m").unit, "um");
  EXPECT_EQ(metricUnit("trocar_force_max_n").unit, "N");
  EXPECT_EQ(metricUnit("status").scale, 1.0);
  EXPECT_EQ(metricUnit("status").unit, "");
}

bool isPng(const std::string& path) {
  const std::string bytes = readFile(path);
  return bytes.size() > 1000 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(SweepPlot, CommandWritesAPngAndRejectsBadUse) {
  ScratchDir tmp("sweep_plot_cmd");
  const std::string csv = writeCsv(tmp, kCsv);
  CommandResult r = testing::rcmsim(
      "sweep-plot '" + csv + "' --metric path_error_std_m --out '" + (tmp / "h.png") + "'", tmp);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(isPng(tmp / "h.png"));
  r = testing::rcmsim(
      "sweep-plot '" + csv + "' --metric no_such_column --out '" + (tmp / "x.png") + "'", tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no column 'no_such_column'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "x.png"));
  r = testing::rcmsim("sweep-plot '" + csv + "' --out '" + (tmp / "x.png") + "'", tmp);
  EXPECT_EQ(r.status, 1);
}

TEST(SweepPlot, TwoAxisSweepWritesBothHeatmapsAndShardsDoNot) {
  ScratchDir tmp("sweep_plot_sweep");
  const std::string base = "sweep '" + kScenarios +
                           "paper_replication.yaml' --quiet --set duration=30 "
                           "--param control.beta=-10,-5 --param control.v_tissue=0.002,0.004 ";
  // 30 s does not finish the path: the points fail its expect (exit 4) but are all drawn
  CommandResult r = testing::rcmsim(base + "--jobs 2 --out '" + (tmp / "all") + "'", tmp);
  ASSERT_EQ(r.status, 4) << r.err;
  // 30 s: past the 24 s approach, so every cell has a value (no grey heatmap)
  const SweepTable t = readSweepCsv(tmp / "all/sweep.csv");
  const plot::HeatmapData h = sweepHeatmapData(t, "path_error_std_m", "control.beta", "control.v_tissue", 1e6);
  int finite = 0;
  for (double v : h.values) finite += std::isfinite(v) ? 1 : 0;
  EXPECT_EQ(finite, 4);
  EXPECT_TRUE(isPng(tmp / "all/heatmap_path_error_std_m.png"));
  EXPECT_TRUE(isPng(tmp / "all/heatmap_rcm_error_max_m.png"));
  r = testing::rcmsim(base + "--shard 1/2 --out '" + (tmp / "s1") + "'", tmp);
  ASSERT_EQ(r.status, 4) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "s1/heatmap_path_error_std_m.png"));
  r = testing::rcmsim(base + "--no-plots --out '" + (tmp / "np") + "'", tmp);
  ASSERT_EQ(r.status, 4) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "np/heatmap_rcm_error_max_m.png"));
}

TEST(SweepPlot, LogAndLinearColourScalesAreChosenAsDocumented) {
  ScratchDir tmp("sweep_plot_scales");
  // values spanning 1000x: automatic = log; spanning 2x: automatic = linear
  const std::string wide = tmp / "wide.csv", narrow = tmp / "narrow.csv", zero = tmp / "zero.csv";
  const std::string head = "# rcmsim sweep grid_points=4\npoint,a,b,status,v_m\n";
  std::ofstream(wide) << head << "0,1,1,0,1e-6\n1,1,2,0,1e-5\n2,2,1,0,1e-4\n3,2,2,0,1e-3\n";
  std::ofstream(narrow) << head << "0,1,1,0,1e-6\n1,1,2,0,1.3e-6\n2,2,1,0,1.6e-6\n3,2,2,0,2e-6\n";
  std::ofstream(zero) << head << "0,1,1,0,0\n1,1,2,0,1e-5\n2,2,1,0,1e-4\n3,2,2,0,1e-3\n";
  auto draw = [&](const std::string& csv, int log_scale, const std::string& png) {
    SweepPlotOptions o;
    o.log_scale = log_scale;
    writeSweepHeatmap(csv, "v_m", png, o);
    return readFile(png);
  };
  const std::string w_auto = draw(wide, -1, tmp / "w_auto.png");
  const std::string w_log = draw(wide, 1, tmp / "w_log.png");
  const std::string w_lin = draw(wide, 0, tmp / "w_lin.png");
  EXPECT_EQ(w_auto, w_log);
  EXPECT_NE(w_auto, w_lin);
  const std::string n_auto = draw(narrow, -1, tmp / "n_auto.png");
  EXPECT_EQ(n_auto, draw(narrow, 0, tmp / "n_lin.png"));
  EXPECT_NE(n_auto, draw(narrow, 1, tmp / "n_log.png"));
  // a zero cannot be coloured on a log scale: --log refuses it, automatic falls back to linear
  EXPECT_THROW(draw(zero, 1, tmp / "z_log.png"), std::runtime_error);
  EXPECT_EQ(draw(zero, -1, tmp / "z_auto.png"), draw(zero, 0, tmp / "z_lin.png"));
}

}  // namespace
}  // namespace rcmsim::app
