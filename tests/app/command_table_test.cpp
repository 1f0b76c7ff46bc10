// The command table: each command's help documents exactly the options it accepts (hidden ones
// aside), so that --help and the parser cannot drift apart, and parsing uses those options.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "rcmsim/app/commands.hpp"

namespace rcmsim::app {
namespace {

std::set<std::string> optionTokens(const std::string& text) {
  std::set<std::string> tokens;
  const std::regex option("--[a-z][a-z-]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), option); it != std::sregex_iterator(); ++it) {
    tokens.insert(it->str());
  }
  return tokens;
}

TEST(CommandTable, EachHelpDocumentsExactlyTheOptionsItsCommandAccepts) {
  ASSERT_EQ(commandNames().size(), 12u);
  for (const std::string& name : commandNames()) {
    SCOPED_TRACE(name);
    const CommandOptions& o = commandOptions(name);
    const std::string help = commandHelpText(name);
    std::set<std::string> accepted = o.flags;
    accepted.insert(o.valued.begin(), o.valued.end());
    accepted.insert(o.repeatable.begin(), o.repeatable.end());
    // every option the help names is accepted (the help may name other commands' options, as in
    // "for test --baseline": those must be options of some command)
    const std::string synopsis = help.substr(0, help.find("\n      "));
    for (const std::string& t : optionTokens(synopsis)) EXPECT_TRUE(accepted.count(t)) << t;
    // every accepted option that is not hidden is in the help
    const std::set<std::string> documented = optionTokens(help);
    for (const std::string& a : accepted) {
      if (!o.hidden.count(a)) {
        EXPECT_TRUE(documented.count(a)) << a << " is not in the help";
      }
    }
  }
}

TEST(CommandTable, ParsingTakesTheTablesOptions) {
  const ParsedArgs a = parseCommandArgs(
      "run", {"s.yaml", "--quiet", "--out", "d", "--param", "a=1", "--param", "b=2"});
  EXPECT_TRUE(a.has("--quiet"));
  EXPECT_EQ(a.value("--out"), "d");
  EXPECT_EQ(a.all("--param").size(), 2u);
  EXPECT_THROW(parseCommandArgs("run", {"s.yaml", "--jobs", "2"}), UsageError);  // sweep's
  EXPECT_NO_THROW(parseCommandArgs("sweep", {"s.yaml", "--jobs", "2"}));
  EXPECT_THROW(commandOptions("bogus"), std::logic_error);
}

}  // namespace
}  // namespace rcmsim::app
