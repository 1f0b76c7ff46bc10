#include "rcmsim/scenario/path_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() /
      ("rcmsim_path_csv_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(ScenarioPathCsv, ReadsRowsSkippingHeaderCommentsAndBlankLines) {
  const std::string f = writeTemp("ok.csv",
                                  "# comment\n\nx, y, z\n0,0,0\n  0.001 , -0.002, -0.003  # tail\n"
                                  "+1e-3 0 -4e-3\n");
  const std::vector<Eigen::Vector3d> p = readPathCsv(f, "s.yaml");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], Eigen::Vector3d(0.001, -0.002, -0.003));
  EXPECT_EQ(p[2], Eigen::Vector3d(0.001, 0.0, -0.004));
  std::filesystem::remove(f);
}

TEST(ScenarioPathCsv, BadRowsNameFileAndLine) {
  const auto errorOf = [](const std::string& text) -> std::string {
    const std::string f = writeTemp("bad.csv", text);
    try {
      readPathCsv(f, "s.yaml");
    } catch (const ScenarioError& e) {
      std::filesystem::remove(f);
      EXPECT_EQ(e.key(), "path.file");
      EXPECT_EQ(e.file(), "s.yaml");
      return std::string(e.what()).substr(std::string(e.what()).rfind(':') - 1);
    }
    std::filesystem::remove(f);
    return "(no error)";
  };
  EXPECT_NE(errorOf("x,y,z\n0,0,0\n1,2\n").find("3: 2 column(s)"), std::string::npos);
  EXPECT_NE(errorOf("x,y,z\ny,z,w\n").find("must be three numbers"), std::string::npos);
  EXPECT_NE(errorOf("0,0,0\n0,nan,0\n").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("# nothing\nx,y,z\n").find("holds no x, y, z rows"), std::string::npos);
  EXPECT_THROW(readPathCsv("/nonexistent/dir/p.csv", "s.yaml"), ScenarioError);
}

}  // namespace
}  // namespace rcmsim::scenario
