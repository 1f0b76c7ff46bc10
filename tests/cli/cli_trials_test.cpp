// The trials of tests/cli/trials.txt: what a new user types, and what rcmsim must answer (its
// exit status, its one line on stderr, and that nothing is half-written or replaced). Each
// trial is a gtest of its own; the file's head says how to write one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

struct Trial {
  std::string name, run;
  int exit{-1};
  std::vector<std::string> err, out, absent, same;
  int lines{-2};  // -2: the default; -1: any
  int line_no{0};
};

// gtest names a failing trial by this, not by its bytes
void PrintTo(const Trial& t, std::ostream* os) { *os << t.name << " (trials.txt:" << t.line_no << ")"; }

std::vector<Trial> readTrials() {
  std::ifstream in(std::string(RCMSIM_TEST_DIR) + "/cli/trials.txt");
  std::vector<Trial> trials;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    const std::string key = colon == std::string::npos ? line : line.substr(0, colon);
    const std::string value = colon == std::string::npos ? "" : line.substr(colon + 2);
    if (key == "trial") {
      trials.push_back({});
      trials.back().name = value;
      trials.back().line_no = n;
      continue;
    }
    if (trials.empty()) throw std::runtime_error("trials.txt:" + std::to_string(n) + ": a line before the first trial");
    Trial& t = trials.back();
    if (key == "run") t.run = value;
    else if (key == "exit") t.exit = std::stoi(value);
    else if (key == "err") t.err.push_back(value);
    else if (key == "out") t.out.push_back(value);
    else if (key == "absent") t.absent.push_back(value);
    else if (key == "same") t.same.push_back(value);
    else if (key == "lines") t.lines = value == "any" ? -1 : std::stoi(value);
    else throw std::runtime_error("trials.txt:" + std::to_string(n) + ": unknown key '" + key + "'");
  }
  return trials;
}

std::string substitute(std::string s, const std::string& scratch) {
  const std::pair<std::string, std::string> vars[] = {
      {"$RCMSIM", std::string("'") + RCMSIM_BINARY + "'"},
      {"$SCENARIOS", std::string("'") + RCMSIM_SCENARIO_DIR + "'"},
      {"$T", "'" + scratch + "'"},
  };
  for (const auto& [name, value] : vars) {
    for (std::size_t at; (at = s.find(name)) != std::string::npos;) s.replace(at, name.size(), value);
  }
  return s;
}

std::string unquoted(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c != '\'') r += c;
  }
  return r;
}

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  if (!s.empty() && s.back() != '\n') ++n;
  return n;
}

class CliTrial : public ::testing::TestWithParam<Trial> {};

TEST_P(CliTrial, AnswersAsTheTrialSays) {
  const Trial& t = GetParam();
  ScratchDir tmp("trial_" + t.name);
  const std::string T = tmp.path().string();
  // the scratch folder every trial starts from
  std::ofstream(tmp / "tiny.yaml") << "name: tiny\nmode: kinematic\nduration: 2\n"
                                      "path:\n  points: [[0, 0, 0], [0, 0, -0.005]]\n";
  std::ofstream(tmp / "notes.txt") << "a user's notes: must never be replaced\n";
  std::ofstream(tmp / "empty.yaml");
  std::filesystem::create_directories(tmp / "dir");
  ASSERT_EQ(runShell("mkfifo '" + (tmp / "fifo") + "'", tmp).status, 0);
  std::vector<std::string> before;
  for (const std::string& p : t.same) before.push_back(readFile(unquoted(substitute(p, T))));

  SCOPED_TRACE("tests/cli/trials.txt:" + std::to_string(t.line_no) + ": " + t.run);
  ASSERT_FALSE(t.run.empty());
  ASSERT_GE(t.exit, 0);
  // one script, under a time limit: a trial that hangs fails instead of holding the suite
  std::ofstream(tmp / "trial.sh") << substitute(t.run, T) << "\n";
  const CommandResult r = runShell("timeout 60 sh '" + (tmp / "trial.sh") + "'", tmp);
  ASSERT_NE(r.status, 124) << "hung (60 s)";
  EXPECT_EQ(r.status, t.exit) << "stdout:\n" << r.out << "stderr:\n" << r.err;
  for (const std::string& e : t.err) EXPECT_NE(r.err.find(e), std::string::npos) << "stderr lacks: " << e << "\n" << r.err;
  for (const std::string& o : t.out) EXPECT_NE(r.out.find(o), std::string::npos) << "stdout lacks: " << o << "\n" << r.out;
  const int lines = t.lines != -2 ? t.lines : (t.exit == 1 || t.exit == 2 ? 1 : -1);
  if (lines >= 0) {
    EXPECT_EQ(countLines(r.err), lines) << r.err;
  }
  for (const char* raw : {"std::", "what()", "stoi", "stod", "stoul", "terminate", "core dumped", "Segmentation"}) {
    EXPECT_EQ(r.err.find(raw), std::string::npos) << "raw text '" << raw << "' on stderr:\n" << r.err;
  }
  for (const std::string& p : t.absent) {
    EXPECT_FALSE(std::filesystem::exists(unquoted(substitute(p, T)))) << p << " was written";
  }
  for (std::size_t i = 0; i < t.same.size(); ++i) {
    const std::string path = unquoted(substitute(t.same[i], T));
    EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
    EXPECT_EQ(readFile(path), before[i]) << path << " was replaced";
  }
}

INSTANTIATE_TEST_SUITE_P(Trials, CliTrial, ::testing::ValuesIn(readTrials()),
                         [](const ::testing::TestParamInfo<Trial>& info) { return info.param.name; });

// the file is read, and holds what it says
TEST(CliTrials, TheTrialsFileHoldsManyTrialsEachWithACommandAndAnExit) {
  const std::vector<Trial> trials = readTrials();
  EXPECT_GE(trials.size(), 70u);
  for (const Trial& t : trials) {
    EXPECT_FALSE(t.run.empty()) << t.name;
    EXPECT_GE(t.exit, 0) << t.name;
  }
}

}  // namespace
}  // namespace rcmsim::testing
