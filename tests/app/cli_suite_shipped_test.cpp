// Every shipped scenario against a baseline of itself: `rcmsim baseline` then `rcmsim test` at
// tolerance 0 pass (the same binary gives the same bits). Whole runs of the shipped scenarios:
// label "scenario", left out of the sanitizer tree like the other ones.
#include <gtest/gtest.h>

#include <string>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(CliSuite, ShippedScenariosPassAgainstTheirOwnBaseline) {
  ScratchDir tmp("suite_shipped");
  const CommandResult b =
      rcmsim("baseline '" + kScenarios + "' --jobs 2 --out '" + (tmp / "base") + "'", tmp);
  ASSERT_EQ(b.status, 0) << b.out << b.err;
  const CommandResult t = rcmsim("test '" + kScenarios + "' --jobs 2 --tolerance 0 --baseline '" +
                                     (tmp / "base") + "' --junit '" + (tmp / "r.xml") +
                                     "' --out '" + (tmp / "out") + "'",
                                 tmp);
  ASSERT_EQ(t.status, 0) << t.out << t.err;
  const std::string x = readFile(tmp / "r.xml");
  const int cases = countOf(x, "<testcase ");
  EXPECT_GE(cases, 9);
  EXPECT_NE(x.find("tests=\"" + std::to_string(cases) + "\" failures=\"0\""), std::string::npos);
  EXPECT_NE(t.out.find(std::to_string(cases) + " cases, " + std::to_string(cases) + " passed"),
            std::string::npos)
      << t.out;
}

}  // namespace
}  // namespace rcmsim::testing
