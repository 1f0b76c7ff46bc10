#include "rcmsim/run/timeseries_writer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcmsim::run {
namespace {

std::filesystem::path scratch(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("rcmsim_ts_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(TimeseriesWriter, HeaderNamesUnitsAndRequiredColumns) {
  const auto h = split(TimeseriesWriter::header());
  for (const char* c : {"t_s", "phase", "rcm_error_m", "path_error_m", "tip_x_m", "tip_y_m", "tip_z_m",
                        "q1_rad", "q7_rad", "qd_cmd1_rad_s", "qd_cmd7_rad_s", "trocar_force_n"}) {
    EXPECT_NE(std::find(h.begin(), h.end(), c), h.end()) << c;
  }
}

// columnCount() sizes the Python arrays and the CSV budget: it is the header's and a row's count
TEST(TimeseriesWriter, TheColumnCountIsTheHeadersAndARowsForSixAndSevenJoints) {
  for (int dof : {6, 7}) {
    TimeseriesRow r;
    r.q_rad = control::JointVector::Zero(dof);
    r.qd_cmd_rad_s = control::JointVector::Zero(dof);
    std::array<double, 64> v{};
    EXPECT_EQ(TimeseriesWriter::rowValues(r, v.data()), TimeseriesWriter::columnCount(dof)) << dof;
    EXPECT_EQ(static_cast<int>(split(TimeseriesWriter::header(dof)).size()), TimeseriesWriter::columnCount(dof)) << dof;
    char buf[4096];
    const std::size_t n = TimeseriesWriter::formatRow(r, buf);
    EXPECT_EQ(static_cast<int>(std::count(buf, buf + n, ',')) + 1, TimeseriesWriter::columnCount(dof)) << dof;
  }
  EXPECT_EQ(TimeseriesWriter::columnCount(7), 41);
}

TEST(TimeseriesWriter, RowsRoundTripExactlyAndAppearOnlyAfterFinish) {
  const auto dir = scratch("rt");
  const auto path = (dir / "timeseries.csv").string();
  TimeseriesRow r;
  r.t_s = 0.1 * 3;
  r.rcm_error_m = 1.2345678901234567e-7;
  r.path_error_m = std::numeric_limits<double>::quiet_NaN();
  r.q_rad << 0.1, -0.2, 0.3, -2.0, 0.5, 2.1, 0.7;
  r.trocar_force_n = 0.25;
  {
    TimeseriesWriter w(path);
    w.write(r);
    w.write(r);
    EXPECT_FALSE(std::filesystem::exists(path));  // still under the temporary name
    w.finish();
    EXPECT_EQ(w.rows(), 2);
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  const auto h = split(header), f = split(line);
  ASSERT_EQ(h.size(), f.size());
  auto col = [&](const std::string& name) {
    return f[std::find(h.begin(), h.end(), name) - h.begin()];
  };
  EXPECT_EQ(std::strtod(col("t_s").c_str(), nullptr), r.t_s);
  EXPECT_EQ(std::strtod(col("rcm_error_m").c_str(), nullptr), r.rcm_error_m);
  EXPECT_EQ(col("path_error_m"), "");  // NaN is an empty field
  EXPECT_EQ(std::strtod(col("q4_rad").c_str(), nullptr), -2.0);
  std::filesystem::remove_all(dir);
}

TEST(TimeseriesWriter, ManyChunksArriveCompleteAndInOrder) {
  // more rows than the chunks in rotation hold: every slot is reused several times (and write()
  // waits whenever the writer thread is all chunks behind)
  const auto dir = scratch("chunks");
  const auto path = (dir / "timeseries.csv").string();
  const int n = TimeseriesWriter::kChunkRows * (TimeseriesWriter::kChunks * 3) + 17;
  std::string expected = TimeseriesWriter::header() + "\n";
  std::array<char, 2048> line{};
  {
    TimeseriesWriter w(path);
    TimeseriesRow r;
    for (int k = 0; k < n; ++k) {
      r.t_s = 0.001 * k;
      r.phase = k % 3;
      r.rcm_error_m = 1e-6 * std::sin(0.01 * k);
      r.q_rad[3] = -2.0 + 1e-4 * k;
      w.write(r);
      expected.append(line.data(), TimeseriesWriter::formatRow(r, line.data()));
    }
    w.finish();
    EXPECT_EQ(w.rows(), n);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(got == expected);  // every row once, in the order written
  std::filesystem::remove_all(dir);
}

TEST(TimeseriesWriter, WriteFailureIsReportedAndLeavesNoFile) {
  // the temporary file is a link to /dev/full: every flush fails with ENOSPC
  const auto dir = scratch("full");
  const auto path = (dir / "timeseries.csv").string();
  std::filesystem::create_symlink("/dev/full", path + ".tmp");
  {
    TimeseriesWriter w(path);
    TimeseriesRow r;
    for (int k = 0; k < 5000; ++k) {
      r.t_s = 0.001 * k;
      w.write(r);
    }
    EXPECT_THROW(w.finish(), std::runtime_error);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  std::filesystem::remove_all(dir);
}

TEST(TimeseriesWriter, UseAfterFinishIsALogicError) {
  const auto dir = scratch("after");
  const auto path = (dir / "timeseries.csv").string();
  TimeseriesWriter w(path);
  w.write(TimeseriesRow{});
  w.finish();
  EXPECT_THROW(w.write(TimeseriesRow{}), std::logic_error);
  EXPECT_THROW(w.finish(), std::logic_error);
  std::filesystem::remove_all(dir);
}

TEST(TimeseriesWriter, AbandonedWriterLeavesNoFile) {
  const auto dir = scratch("abandon");
  const auto path = (dir / "timeseries.csv").string();
  {
    TimeseriesWriter w(path);
    w.write(TimeseriesRow{});
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(TimeseriesWriter, UnwritableFolderThrows) {
  EXPECT_THROW(TimeseriesWriter("/nonexistent-folder-rcmsim/timeseries.csv"), std::runtime_error);
}

}  // namespace
}  // namespace rcmsim::run
