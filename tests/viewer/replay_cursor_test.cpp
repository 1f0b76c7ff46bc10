// viewer::ReplayCursor: a seek lands where playing on would have, trace and figure included.
#include "rcmsim/viewer/replay_cursor.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "rcmsim/run/timeseries_writer.hpp"

namespace rcmsim::viewer {
namespace {

TEST(ReplayCursor, ASeekIsWherePlayingOnArrives) {
  const auto dir = std::filesystem::temp_directory_path() / ("rcmsim_cursor_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "timeseries.csv").string();
  {
    run::TimeseriesWriter w(csv, 6);
    for (int i = 0; i <= 20000; ++i) {  // 20 s at 1 kHz, the tip on a circle
      run::TimeseriesRow r;
      r.t_s = 0.001 * i;
      r.q_rad = control::JointVector::Constant(6, 0.001 * i);
      r.qd_cmd_rad_s = control::JointVector::Zero(6);
      r.p_WT = Eigen::Vector3d(0.1 * std::cos(r.t_s), 0.1 * std::sin(r.t_s), 0.0);
      r.rcm_error_m = 1e-6 * (1 + i % 7);
      w.write(r);
    }
    w.finish();
  }
  const ReplayLog log(csv, 6);
  render::SceneDecor played_decor, sought_decor;
  ReplayCursor played(log, played_decor), sought(log, sought_decor);
  for (double t = 0.0; t < 15.0; t += 0.0333) played.advance(t);
  played.advance(15.0);
  sought.seek(15.0);
  EXPECT_EQ(played.state().row, 15000);
  EXPECT_EQ(sought.state().row, played.state().row);
  EXPECT_EQ(sought.state().q, played.state().q);
  EXPECT_EQ(sought_decor.tracePointCount(), played_decor.tracePointCount());
  EXPECT_GT(played_decor.tracePointCount(), 100);
  EXPECT_EQ(sought.figure().size(), played.figure().size());
  EXPECT_EQ(sought.figure().newestRcmValue(), played.figure().newestRcmValue());
  // back in time: a seek; the figure holds only what came before
  played.advance(2.0);
  EXPECT_EQ(played.state().row, 2000);
  EXPECT_EQ(played.figure().size(), 61);  // 0 to 2 s at 30 a second
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rcmsim::viewer
