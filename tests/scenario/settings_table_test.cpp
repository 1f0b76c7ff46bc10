// The settings declared once: the docs' key tables are the table's, every rule of every setting
// refuses a value that breaks it (naming the key), defaults load, and the YAML written from
// the table loads back to the same settings.
#include "rcmsim/scenario/settings_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"

namespace rcmsim::scenario {
namespace {

const char* kMinimal = "name: t\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n";

std::string docsBlock(const std::string& section) {
  std::ifstream in(std::string(RCMSIM_TEST_DIR) + "/../docs/scenario-format.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::string open = "<!-- settings:" + section;
  const auto a = text.find(open);
  if (a == std::string::npos) return "(no block)";
  const auto start = text.find('\n', a) + 1;
  const auto end = text.find("<!-- /settings -->", start);
  return text.substr(start, end - start);
}

TEST(SettingsTable, TheDocsKeyTablesAreTheTables) {
  EXPECT_EQ(settingsSections().size(), 10u);
  for (const std::string& section : settingsSections()) {
    SCOPED_TRACE(section);
    // `rcmsim info --settings` prints the same text: paste it between the markers
    EXPECT_EQ(docsBlock(section), settingsMarkdown(section));
  }
}

TEST(SettingsTable, EveryRuleRefusesAValueThatBreaksIt) {
  const double period = 0.001;
  int checked = 0;
  for (const SettingInfo& s : settingsTable()) {
    // enums, and numbers only required to be finite (the reader refuses NaN and inf anywhere)
    if (s.unit == "enum" || s.range.empty() || s.range == "finite") continue;
    // one value outside the first rule of each setting
    std::string bad;
    const std::string& r = s.range;
    if (r.rfind("> 0", 0) == 0 || r.rfind(">= 0", 0) == 0) bad = "-1";
    else if (r.rfind("< 0", 0) == 0) bad = "1";
    else if (r.rfind("[", 0) == 0 || r.rfind("(", 0) == 0) {
      // above the range's upper bound
      const double hi = std::stod(r.substr(r.find(", ") + 2));
      bad = std::to_string(hi + 1.0 + std::abs(hi));
    }
    else if (r.rfind("integer >=", 0) == 0) bad = "0";
    else if (r.rfind("integer", 0) == 0) bad = "100000";
    else if (r.rfind("even", 0) == 0) bad = "17";
    ASSERT_FALSE(bad.empty()) << s.key << ": " << r;
    SCOPED_TRACE(s.key + "=" + bad);
    try {
      loadScenarioFromString(kMinimal, "t.yaml", {{s.key, bad}});
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), s.key);
      EXPECT_NE(std::string(e.what()).find("(set by --param)"), std::string::npos) << e.what();
    }
    // and a gain beyond the discrete loop's stability limit
    if (r.find("*period <= 2") != std::string::npos) {
      const std::string big = std::to_string(3.0 / period * (s.key == "control.beta" ? -1 : 1));
      try {
        loadScenarioFromString(kMinimal, "t.yaml", {{s.key, big}});
        ADD_FAILURE() << "accepted " << big;
      } catch (const ScenarioError& e) {
        EXPECT_EQ(e.key(), s.key);
        EXPECT_NE(std::string(e.what()).find("must be <= 2"), std::string::npos) << e.what();
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(SettingsTable, TheDefaultsLoadAndTheYamlLoadsBackTheSame) {
  const Scenario d = loadScenarioFromString(kMinimal, "t.yaml");
  for (const SettingInfo& s : settingsTable()) {
    SCOPED_TRACE(s.key);
    // a default given explicitly is accepted (derived defaults such as `-beta` are not values)
    if (s.default_text.find('`') != std::string::npos && s.unit != "enum") continue;
    if (s.default_text == "unset") continue;  // an optional threshold
    std::string v = s.default_text;
    if (s.unit == "enum") v = v.substr(1, v.size() - 2);
    EXPECT_NO_THROW(loadScenarioFromString(kMinimal, "t.yaml", {{s.key, v}}));
  }
  // every setting changed from its default, written and read back
  const Scenario changed = loadScenarioFromString(
      kMinimal, "t.yaml",
      {{"control.lambda", "7"}, {"control.method", "weighted"}, {"control.augmented.k_task", "4"},
       {"control.weighted.w_rcm", "3"}, {"control.limits", "report"}, {"sensing.command_delay", "3"},
       {"sensing.joint_noise_std", "1e-5"}});
  const Scenario back = loadScenarioFromString(toYaml(changed), "back.yaml");
  EXPECT_EQ(back.control.lambda, 7.0);
  EXPECT_EQ(back.control.method, ControlMethodKind::Weighted);
  EXPECT_EQ(back.control.augmentedKTask(), 4.0);
  EXPECT_EQ(back.control.weighted_w_rcm, 3.0);
  EXPECT_EQ(back.control.limits, LimitsMode::Report);
  EXPECT_EQ(back.sensing.command_delay, 3);
  EXPECT_EQ(back.sensing.joint_noise_std, 1e-5);
  EXPECT_EQ(toYaml(back).substr(toYaml(back).find("control:")),
            toYaml(changed).substr(toYaml(changed).find("control:")));
  EXPECT_EQ(d.control.period, 0.001);
}

}  // namespace
}  // namespace rcmsim::scenario

namespace rcmsim::scenario {
namespace {

TEST(EnumNames, TheControlLibrarysNamesAreTheScenarios) {
  // control.method and control.limits are the control library's own enums: its toString()
  // (metrics.json's controller and limits_mode) must spell them as the scenario table does
  for (const auto& [name, value] : enumChoices<ControlMethodKind>()) {
    EXPECT_EQ(std::string(control::toString(value)), name);
  }
  for (const auto& [name, value] : enumChoices<LimitsMode>()) {
    EXPECT_EQ(std::string(control::toString(value)), name);
  }
  EXPECT_EQ(enumNameList<ControlMethodKind>(), "task_priority, augmented_jacobian, weighted");
}

}  // namespace
}  // namespace rcmsim::scenario
