// `rcmsim sweep` / `sweep-merge`: rows are the same to the bit for any --jobs and sharding, and a
// failed point is recorded without stopping the sweep.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <string>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

TEST(CliSweep, JobsAndShardsGiveTheSameFile) {
  ScratchDir tmp("sweep");
  // beta = 3 is invalid (must be < 0): points 4 and 5 fail with status 2 and the others still
  // run; points 1 and 3 (v_tissue 4 mm/s) miss the scenario's bands (status 4). A sweep with a
  // failed point exits 4 and names the first (each shard holds some of them)
  const std::string base = "sweep '" + kScenarios + "paper_replication.yaml' --quiet "
                           "--param control.beta=-10,-5,3 --param control.v_tissue=0.002:0.004:2 ";
  const CommandResult r1 = rcmsim(base + "--jobs 1 --out '" + (tmp / "j1") + "'", tmp);
  ASSERT_EQ(r1.status, 4) << r1.err;
  EXPECT_NE(r1.err.find("4 of 6 points failed"), std::string::npos) << r1.err;
  EXPECT_NE(r1.err.find("the first: point 1: expect.rcm_error_max: measured"), std::string::npos) << r1.err;
  ASSERT_EQ(rcmsim(base + "--jobs 2 --out '" + (tmp / "j2") + "'", tmp).status, 4);
  for (int i = 1; i <= 2; ++i) {
    const CommandResult r = rcmsim(base + "--jobs 2 --shard " + std::to_string(i) + "/2 --out '" +
                                       (tmp / ("s" + std::to_string(i))) + "'", tmp);
    ASSERT_EQ(r.status, 4) << r.err;
  }
  const CommandResult m = rcmsim("sweep-merge --out '" + (tmp / "merged.csv") + "' '" + (tmp / "s2/sweep.csv") +
                                     "' '" + (tmp / "s1/sweep.csv") + "'", tmp);
  ASSERT_EQ(m.status, 0) << m.err;

  const std::string j1 = readFile(tmp / "j1/sweep.csv");
  // line 1, the identity (scenario hash, 2 axes, --set), the header, 6 points
  EXPECT_EQ(lineCount(j1), 1 + 4 + 1 + 6);
  EXPECT_TRUE(j1 == readFile(tmp / "j2/sweep.csv")) << "--jobs 1 and --jobs 2 differ";
  EXPECT_TRUE(j1 == readFile(tmp / "merged.csv")) << "merged shards differ from the single sweep";
  EXPECT_NE(j1.find(",3,0.002,2,"), std::string::npos) << "the invalid point is recorded with status 2\n" << j1;
  EXPECT_NE(j1.find("control.beta"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp / "j1/sweep.partial.csv"));
}

TEST(CliSweep, MalformedOptionsAreABadCommandLine) {
  ScratchDir tmp("sweep_usage");
  const std::string base = "sweep '" + kScenarios + "paper_replication.yaml' --quiet ";
  EXPECT_EQ(rcmsim(base + "--param control.beta=-10,-5 --shard 3/2 --out '" + (tmp / "a") + "'", tmp).status, 1);
  EXPECT_EQ(rcmsim(base + "--param control.beta=1:2:x --out '" + (tmp / "b") + "'", tmp).status, 1);
  EXPECT_EQ(rcmsim(base + "--param control.beta --out '" + (tmp / "c") + "'", tmp).status, 1);
  // a well-formed option naming a key that does not exist is bad input, refused before any
  // point runs (exit 2), the reason shown
  const CommandResult all = rcmsim(base + "--param control.lamda=1,2 --out '" + (tmp / "d") + "'", tmp);
  EXPECT_EQ(all.status, 2) << all.err;
  EXPECT_NE(all.err.find("did you mean 'lambda'"), std::string::npos) << all.err;
  // for run: '--param KEY' without '=' is a bad command line, a bad value is bad input
  EXPECT_EQ(rcmsim("run '" + kScenarios + "paper_replication.yaml' --param control.beta --out '" + (tmp / "e") + "'", tmp).status, 1);
  EXPECT_EQ(rcmsim("run '" + kScenarios + "paper_replication.yaml' --param control.beta=abc --out '" + (tmp / "f") + "'", tmp).status, 2);
}

TEST(CliSweep, AnAxisNoValueOfWhichLoadsIsRefusedBeforeAnythingRuns) {
  ScratchDir tmp("sweep_axis");
  // a misspelled key: every point would fail; the sweep is bad input (exit 2), not a failed
  // threshold (4), and nothing is written
  const CommandResult r = rcmsim("sweep '" + kScenarios + "default.yaml' --quiet --param "
                                 "control.lamda=1,2 --out '" + (tmp / "out") + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(countOf(r.err, "\n"), 1) << r.err;
  EXPECT_NE(r.err.find("sweep axis control.lamda: no value of it gives a valid scenario; the "
                       "first: "),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'lambda'?"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(tmp / "out") / "sweep.csv"));
  // an axis with one good value runs: its bad value fails its own points only
  const CommandResult some = rcmsim("sweep '" + kScenarios + "default.yaml' --quiet --param "
                                    "control.beta=3,-5 --set duration=0.5 --out '" + (tmp / "some") +
                                    "'", tmp);
  EXPECT_EQ(some.status, 4) << some.err;
  EXPECT_NE(some.err.find("the first: point 0: " + kScenarios + "default.yaml: control.beta: 3 must be < 0"),
            std::string::npos) << some.err;
}

TEST(CliSweep, ARunThatNeverInsertsHasEmptyCellsNotFalseZeros) {
  ScratchDir tmp("sweep_never");
  const CommandResult r = rcmsim("sweep '" + kScenarios + "default.yaml' --quiet --no-plots "
                                 "--param control.approach_gain=0.001,0.002 --set duration=1 "
                                 "--out '" + (tmp / "out") + "'", tmp);
  ASSERT_EQ(r.status, 4) << r.err;
  const std::string csv = readFile(tmp / "out/sweep.csv");
  // the header: the first line after the comment lines
  const std::size_t at = csv.find("\npoint,") + 1;
  const std::string header = csv.substr(at, csv.find('\n', at) - at);
  std::vector<std::string> names, cells;
  std::stringstream h(header);
  for (std::string f; std::getline(h, f, ',');) names.push_back(f);
  const std::string row0 = csv.substr(csv.find("\n0,") + 1, csv.find('\n', csv.find("\n0,") + 1) - csv.find("\n0,") - 1);
  // the reason holds no comma here: a plain split finds the cells
  std::stringstream c(row0);
  for (std::string f; std::getline(c, f, ',');) cells.push_back(f);
  cells.resize(names.size());
  const auto cell = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return cells[i];
    }
    return std::string("(no column)");
  };
  EXPECT_EQ(cell("reached_insertion"), "false");
  EXPECT_EQ(cell("approach_duration_s"), "");
  EXPECT_EQ(cell("rcm_error_max_m"), "");
  EXPECT_EQ(cell("path_progress"), "0");
  EXPECT_EQ(cell("sim_time_s"), "1");
}

// --resume keeps the rows it finds and runs only the points that are missing: a stored row
// that was edited stays as it is (a resume that recomputed every point would restore it)
TEST(CliSweep, AResumeKeepsTheRowsItFindsAndRunsOnlyTheMissingPoints) {
  ScratchDir tmp("sweep_resume_rows");
  const std::string sweep = "sweep '" + kScenarios + "paper_replication.yaml' --param control.beta=-10,-8,-6,-5 --no-plots ";
  ASSERT_EQ(rcmsim(sweep + "--quiet --out '" + (tmp / "full") + "'", tmp).status, 0);
  const std::string full = readFile(tmp / "full/sweep.csv");
  std::vector<std::string> lines;
  {
    std::istringstream in(full);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 9u);  // 4 comment lines, the header, 4 points
  // points 0 and 2 done, point 0 with a marker for its RCM max
  std::string row0 = lines[5];
  const std::size_t column = [&] {
    std::istringstream h(lines[4]);
    std::size_t i = 0;
    for (std::string name; std::getline(h, name, ','); ++i) {
      if (name == "rcm_error_max_m") return i;
    }
    return std::string::npos;
  }();
  ASSERT_NE(column, std::string::npos);
  std::size_t a = 0;
  for (std::size_t i = 0; i < column; ++i) a = row0.find(',', a) + 1;
  row0.replace(a, row0.find(',', a) - a, "0.123");
  std::filesystem::create_directories(tmp / "cut");
  std::ofstream(tmp / "cut/sweep.partial.csv") << lines[0] << "\n" << lines[1] << "\n" << lines[2] << "\n"
                                                << lines[3] << "\n" << lines[4] << "\n" << row0 << "\n"
                                                << lines[7] << "\n";
  const CommandResult r = rcmsim(sweep + "--resume '" + (tmp / "cut") + "'", tmp);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 points taken from the interrupted sweep"), std::string::npos) << r.out;
  std::string expected = full;
  expected.replace(expected.find(lines[5]), lines[5].size(), row0);
  EXPECT_EQ(readFile(tmp / "cut/sweep.csv"), expected);
}

// a sweep's identity (docs/sweeps.md): the scenario's content, the axes with their values and
// the --set pairs are in sweep.csv's head; --resume and sweep-merge refuse another sweep's rows,
// naming what differs
TEST(CliSweep, ResumeAndMergeRefuseTheRowsOfAnotherSweepNamingWhatDiffers) {
  namespace fs = std::filesystem;
  ScratchDir tmp("sweep_identity");
  const std::string scenario = kScenarios + "paper_replication.yaml";
  const std::string sweep = "sweep '" + scenario + "' --quiet --no-plots ";
  ASSERT_EQ(rcmsim(sweep + "--param control.beta=-10,-5 --set output.log_every=2 --out '" + (tmp / "a") + "'", tmp).status, 0);
  const std::string done = readFile(tmp / "a/sweep.csv");
  EXPECT_NE(done.find("\n# axis control.beta: -10,-5\n# set: output.log_every=2\npoint,"), std::string::npos) << done;
  EXPECT_NE(done.find("\n# scenario_fnv1a64: "), std::string::npos) << done;
  // an interrupted sweep's partial file holds the same head: resume it under other settings
  const auto partial = [&] { fs::copy_file(tmp / "a/sweep.csv", tmp / "a/sweep.partial.csv",
                                           fs::copy_options::overwrite_existing); };
  struct Case {
    std::string args, differs;
  };
  std::string other = readFile(scenario);
  other.replace(other.find("lambda: 10"), 10, "lambda: 9");
  const std::string other_file = tmp / "other.yaml";
  std::ofstream(other_file) << other;
  // (the other file's csv path is relative: point it at the shipped one)
  std::string text = readFile(other_file);
  const std::string key = "file: paper_replication_path.csv";
  if (text.find(key) != std::string::npos) {
    text.replace(text.find(key), key.size(), "file: " + kScenarios + "paper_replication_path.csv");
    std::ofstream(other_file) << text;
  }
  const std::vector<Case> cases = {
      {sweep + "--param control.beta=-10,-6 --set output.log_every=2", "'# axis control.beta: -10,-5', not '# axis control.beta: -10,-6'"},
      {sweep + "--param control.beta=-10,-5 --set output.log_every=3", "'# set: output.log_every=2', not '# set: output.log_every=3'"},
      {"sweep '" + other_file + "' --quiet --no-plots --param control.beta=-10,-5 --set output.log_every=2", "# scenario_fnv1a64: "},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    partial();
    const CommandResult r = rcmsim(c.args + " --resume '" + (tmp / "a") + "'", tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("written by another sweep"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.differs), std::string::npos) << r.err;
  }
  // the same sweep resumes: nothing left to run, the same bytes
  partial();
  const CommandResult same = rcmsim(sweep + "--param control.beta=-10,-5 --set output.log_every=2 --resume '" + (tmp / "a") + "'", tmp);
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(readFile(tmp / "a/sweep.csv"), done);

  // shards of two sweeps, one kinematic and one dynamic: not merged
  ASSERT_EQ(rcmsim(sweep + "--param control.beta=-10,-5 --set output.log_every=2 --shard 1/2 --out '" + (tmp / "s1") + "'", tmp).status, 0);
  ASSERT_EQ(rcmsim(sweep + "--param control.beta=-10,-5 --set output.log_every=2 --set mode=dynamic "
                   "--set physics.timestep=0.001 --shard 2/2 --out '" + (tmp / "s2") + "'", tmp).status,
            4);  // the kinematic scenario's bands do not fit a dynamic run: status 4, rows written
  const CommandResult m = rcmsim("sweep-merge --out '" + (tmp / "m.csv") + "' '" + (tmp / "s1") + "' '" + (tmp / "s2") + "'", tmp);
  EXPECT_EQ(m.status, 2) << m.err;
  EXPECT_NE(m.err.find("not a shard of the sweep of"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("# set: output.log_every=2; mode=dynamic; physics.timestep=0.001"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(tmp / "m.csv"));
}

TEST(CliSweep, MergeRejectsIncompleteShards) {
  ScratchDir tmp("sweep_merge");
  const std::string base = "sweep '" + kScenarios + "paper_replication.yaml' --quiet --param control.beta=-10,-5 ";
  ASSERT_EQ(rcmsim(base + "--shard 1/2 --out '" + (tmp / "s1") + "'", tmp).status, 0);
  const CommandResult m = rcmsim("sweep-merge --out '" + (tmp / "m.csv") + "' '" + (tmp / "s1/sweep.csv") + "'", tmp);
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("missing"), std::string::npos) << m.err;
}

TEST(CliSweep, DynamicPointsShareOrRebuildTheModelWithoutChangingResults) {
  ScratchDir tmp("sweep_dyn");
  // 12 s: the 10 s approach and 2 s of insertion, so that the rows hold insertion metrics
  const std::string base = "sweep '" + kScenarios + "default.yaml' --quiet --set duration=12 "
                           "--param trocar.stiffness=300,600 ";
  // 12 s does not finish the path, so both points fail the scenario's expect: exit 4
  ASSERT_EQ(rcmsim(base + "--jobs 1 --out '" + (tmp / "a") + "'", tmp).status, 4);
  ASSERT_EQ(rcmsim(base + "--jobs 2 --out '" + (tmp / "b") + "'", tmp).status, 4);
  const std::string csv = readFile(tmp / "a/sweep.csv");
  EXPECT_TRUE(csv == readFile(tmp / "b/sweep.csv"));
  // both points reached the insertion and measured it: the comparison is not of empty rows
  EXPECT_EQ(countOf(csv, ",true,duration,true,"), 2) << csv;
  EXPECT_EQ(csv.find(",,"), std::string::npos) << "an empty metric column\n" << csv;
}

}  // namespace
}  // namespace rcmsim::testing
