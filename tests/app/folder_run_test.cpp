// app::FolderRun: runToFolder in steps; stepped to its end it writes what runToFolder writes,
// and dropped before its end it leaves no timeseries.csv and no pointer in its runner.
#include "rcmsim/app/folder_run.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::app {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FolderRun, SteppedToItsEndItIsRunToFolderAndDroppedItLeavesNoCsv) {
  const fs::path dir = fs::temp_directory_path() / ("rcmsim_folder_run_" + std::to_string(::getpid()));
  const scenario::Scenario s = scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml");
  FolderRunOptions o;
  o.plots = false;
  o.max_time = 1.0;
  o.out_dir = (dir / "whole").string();
  run::Runner a(s, RCMSIM_MODEL_DIR);
  const run::RunMetrics whole = runToFolder(a, o);
  o.out_dir = (dir / "steps").string();
  run::Runner b(s, RCMSIM_MODEL_DIR);
  run::RunMetrics steps;
  {
    FolderRun f(b, o);
    while (f.advance()) {
    }
    steps = f.finish();
    EXPECT_THROW(f.finish(), std::logic_error);
  }
  EXPECT_EQ(steps.control_steps, whole.control_steps);
  const std::string csv = readFile(dir / "whole/timeseries.csv");
  EXPECT_GT(csv.size(), 1000u);
  EXPECT_EQ(readFile(dir / "steps/timeseries.csv"), csv);
  EXPECT_TRUE(fs::exists(dir / "steps/metrics.json"));

  // dropped mid-run: no timeseries.csv (nor its temporary), the runner's run gone with it
  o.out_dir = (dir / "dropped").string();
  run::Runner c(s, RCMSIM_MODEL_DIR);
  {
    FolderRun f(c, o);
    for (int i = 0; i < 50; ++i) ASSERT_TRUE(f.advance());
  }
  EXPECT_THROW(c.advance(), std::logic_error);
  for (const auto& e : fs::directory_iterator(dir / "dropped")) {
    EXPECT_EQ(e.path().filename().string().find("timeseries"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rcmsim::app
