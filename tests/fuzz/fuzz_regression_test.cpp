// Every input the fuzzers found a bug with stays a test: each file in
// tests/fuzz/regressions/<target>/ goes through its harness on every build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "harnesses.hpp"

namespace rcmsim::fuzz {
namespace {

using Harness = void (*)(const std::uint8_t*, std::size_t);

// every regular file of `dir` with one of `extensions` (any, when empty) through `harness`,
// which aborts on a broken contract; returns how many went through
int replay(const std::filesystem::path& dir, Harness harness, const std::vector<std::string>& extensions = {}) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README") continue;
    const std::string ext = entry.path().extension().string();
    if (!extensions.empty() && std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    harness(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  std::printf("  %s: %d inputs replayed\n", dir.string().c_str(), n);
  return n;
}

std::filesystem::path regressions(const char* target) {
  return std::filesystem::path(RCMSIM_TEST_DIR) / "fuzz/regressions" / target;
}

// each folder holds at least the inputs it was started with, so a replay of nothing (a moved
// folder, a wrong extension filter) fails instead of passing
TEST(FuzzRegressions, ScenarioInputs) { EXPECT_GE(replay(regressions("scenario"), scenarioText), 3); }
TEST(FuzzRegressions, PathCsvInputs) { EXPECT_GE(replay(regressions("path_csv"), pathCsvText), 3); }
TEST(FuzzRegressions, UrdfInputs) { EXPECT_GE(replay(regressions("urdf"), urdfText), 3); }

// the seed corpus of each fuzz target goes through its harness too: the shipped scenarios and
// the bad-input fixtures (YAML and CSV), and the shipped and fixture URDFs
TEST(FuzzRegressions, SeedCorpusKeepsTheContract) {
  int yaml = 0, csv = 0, urdf = 0;
  for (const char* d : {RCMSIM_SCENARIO_DIR, RCMSIM_TEST_DIR "/scenario/bad"}) {
    yaml += replay(d, scenarioText, {".yaml", ".yml"});
    csv += replay(d, pathCsvText, {".csv"});
  }
  for (const char* d : {RCMSIM_MODEL_DIR, RCMSIM_TEST_DIR "/description/urdf"}) {
    urdf += replay(d, urdfText, {".urdf"});
  }
  EXPECT_GE(yaml, 12);
  EXPECT_GE(csv, 2);
  EXPECT_GE(urdf, 15);
}

}  // namespace
}  // namespace rcmsim::fuzz
