// The settings declared once: the docs' key tables are the table's, every rule of every setting
// refuses a value that breaks it (naming the key), defaults load, and the YAML written from
// the table loads back to the same settings.
#include "rcmsim/scenario/settings_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"

namespace rcmsim::scenario {
namespace {

const char* kMinimal = "name: t\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n";
// a path whose type admits every generator key (entry_depth, radius, pitch, turns, ...)
const char* kHelix = "name: t\npath:\n  type: helix\n";

// the base file for a setting: the path's generator keys need a helix
const char* baseFor(const std::string& key) {
  for (const char* k : {"path.entry_depth", "path.radius", "path.pitch", "path.turns",
                        "path.points_per_turn"}) {
    if (key == k) return kHelix;
  }
  return kMinimal;
}

std::string io_number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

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
  // every section of a scenario file, the top-level keys included
  EXPECT_EQ(settingsSections(),
            (std::vector<std::string>{"top-level", "kinematic", "control", "physics", "robot",
                                      "tool", "trocar", "path", "watchdog", "output", "sensing",
                                      "disturbance", "patient", "expect"}));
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
    else if (r.rfind("integer >= ", 0) == 0) bad = std::to_string(std::stoi(r.substr(11)) - 1);
    else if (r.rfind("integer", 0) == 0) bad = "100000";
    else if (r.rfind("even", 0) == 0) bad = "17";
    ASSERT_FALSE(bad.empty()) << s.key << ": " << r;
    // a per-joint list: the rule holds for each value, and the error names the one that breaks it
    std::string bad_key = s.key;
    if (s.per_joint) {
      bad = "[" + bad + ", 1, 1, 1, 1, 1, 1]";
      bad_key += "[0]";
    } else if (s.components == 3 || s.components == 2) {
      // the other components valid (sizes must be > 0)
      const std::string ok = r.rfind("> 0", 0) == 0 ? "0.5" : "0";
      bad = "[" + ok + ", " + bad + (s.components == 3 ? ", " + ok : "") + "]";
      bad_key += "[1]";
    }
    SCOPED_TRACE(s.key + "=" + bad);
    try {
      loadScenarioFromString(baseFor(s.key), "t.yaml", {{s.key, bad}});
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), bad_key);
      EXPECT_NE(std::string(e.what()).find("must be"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("(set by --param)"), std::string::npos) << e.what();
    }
    // and a gain beyond the discrete loop's stability limit
    if (r.find("*period <= 2") != std::string::npos) {
      const std::string big = std::to_string(3.0 / period * (s.key == "control.beta" ? -1 : 1));
      try {
        loadScenarioFromString(baseFor(s.key), "t.yaml", {{s.key, big}});
        ADD_FAILURE() << "accepted " << big;
      } catch (const ScenarioError& e) {
        EXPECT_EQ(e.key(), s.key);
        EXPECT_NE(std::string(e.what()).find("must be <= 2"), std::string::npos) << e.what();
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 40);
}

TEST(SettingsTable, TheDefaultsLoadAndTheYamlLoadsBackTheSame) {
  const Scenario d = loadScenarioFromString(kMinimal, "t.yaml");
  for (const SettingInfo& s : settingsTable()) {
    SCOPED_TRACE(s.key);
    // a default given explicitly is accepted (derived defaults such as `-beta` are not values)
    if (!s.default_is_value) continue;
    std::string v = s.default_text;
    if (s.unit == "enum") v = v.substr(1, v.size() - 2);
    EXPECT_NO_THROW(loadScenarioFromString(baseFor(s.key), "t.yaml", {{s.key, v}}));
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
  EXPECT_EQ(back.control.weighted.w_rcm, 3.0);
  EXPECT_EQ(back.control.limit_mode, LimitsMode::Report);
  EXPECT_EQ(back.sensing.command_delay, 3);
  EXPECT_EQ(back.sensing.joint_noise_std, 1e-5);
  EXPECT_EQ(toYaml(back).substr(toYaml(back).find("control:")),
            toYaml(changed).substr(toYaml(changed).find("control:")));
  EXPECT_EQ(d.control.period, 0.001);
}

// the value that YAML text written by toYaml() gives `key` ("control.augmented.k_task"), found by
// its nesting (two spaces a level), comments dropped; "(missing)" when it is not there
std::string yamlValue(const std::string& yaml, const std::string& key) {
  std::vector<std::string> parts;
  for (std::size_t a = 0, b; a <= key.size(); a = b + 1) {
    b = key.find('.', a);
    if (b == std::string::npos) b = key.size();
    parts.push_back(key.substr(a, b - a));
  }
  std::istringstream in(yaml);
  std::string line;
  std::size_t level = 0;
  while (std::getline(in, line)) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || line[indent] == '#') continue;
    if (indent < 2 * level) return "(missing)";  // left the section without finding it
    if (indent != 2 * level) continue;
    const std::string head = parts[level] + ":";
    if (line.compare(indent, head.size(), head) != 0) continue;
    if (level + 1 < parts.size()) {
      ++level;
      continue;
    }
    std::string v = line.substr(indent + head.size());
    const std::size_t comment = v.find("  #");
    if (comment != std::string::npos) v = v.substr(0, comment);
    const std::size_t a = v.find_first_not_of(' ');
    return a == std::string::npos ? "" : v.substr(a);
  }
  return "(missing)";
}

// Every numeric setting changed from its default appears in toYaml() with the value it was
// given, and reads back to it: a key that the writer drops, or writes under another name, fails
// here (comparing two dumps with each other could not see it: the key would vanish from both).
TEST(SettingsTable, EveryChangedNumberIsWrittenWithItsValueAndReadBack) {
  int checked = 0;
  std::vector<std::string> unchanged;
  for (const SettingInfo& s : settingsTable()) {
    if (!s.default_is_value || s.per_joint || s.components != 1 || s.unit == "enum" || s.unit == "string") continue;
    double d = 0.0;
    try {
      d = std::stod(s.default_text);
    } catch (const std::exception&) {
      continue;  // not a number (a flag, a list)
    }
    const bool integer = s.range.find("integer") != std::string::npos || s.range.find("even") != std::string::npos;
    std::vector<std::string> candidates;
    if (integer) {
      for (int k : {2, 1, 4}) candidates.push_back(std::to_string(static_cast<long>(d) + k));
    } else {
      for (double f : {1.25, 0.8, 2.0}) {
        if (d != 0.0) candidates.push_back(io_number(d * f));
      }
      for (const char* v : {"0.5", "0.001", "1", "-0.5"}) candidates.push_back(v);
    }
    bool done = false;
    for (const std::string& v : candidates) {
      Scenario changed;
      std::vector<ParamOverride> params{{s.key, v}};
      // the incision readings are read only when the controller measures the incision
      if (s.key.rfind("sensing.trocar_", 0) == 0 || s.key.rfind("sensing.wr", 0) == 0 ||
          s.key.rfind("sensing.wall_", 0) == 0 || s.key.rfind("sensing.breathing_", 0) == 0) {
        params.push_back({"control.incision_estimate", "measured"});
      }
      try {
        changed = loadScenarioFromString(baseFor(s.key), "t.yaml", params);
      } catch (const ScenarioError&) {
        continue;  // outside its range, or against another rule: the next candidate
      }
      SCOPED_TRACE(s.key + "=" + v);
      const std::string y = toYaml(changed);
      const std::string written = yamlValue(y, s.key);
      ASSERT_NE(written, "(missing)") << y;
      EXPECT_DOUBLE_EQ(std::stod(written), std::stod(v));
      const Scenario back = loadScenarioFromString(y, "back.yaml");
      const std::string again = yamlValue(toYaml(back), s.key);
      ASSERT_NE(again, "(missing)");
      EXPECT_DOUBLE_EQ(std::stod(again), std::stod(v));
      done = true;
      break;
    }
    if (done) {
      ++checked;
    } else {
      unchanged.push_back(s.key);
    }
  }
  std::printf("  %d numeric settings changed and read back; no candidate value loaded for %zu:",
              checked, unchanged.size());
  for (const std::string& k : unchanged) std::printf(" %s", k.c_str());
  std::printf("\n");
  EXPECT_GE(checked, 49);
  EXPECT_TRUE(unchanged.empty());
}

// the sections with their own shapes (per-joint lists, auto, paths, a path type's keys) are
// written and read back the same, whatever is set
TEST(SettingsTable, RobotAndPathLoadBackTheSame) {
  const auto body = [](const std::string& yaml) { return yaml.substr(yaml.find("\nname:")); };
  const std::vector<std::vector<ParamOverride>> cases = {
      {{"robot.urdf", "arm.urdf"}, {"robot.tip_link", "flange"}, {"robot.package_path", "[m]"},
       {"robot.joint_friction", "[1, 2, 3, 4, 5, 6, 7]"},
       {"robot.base_pose", "{xyz: [0.1, 0, 0], rpy: [0, 0, 0.5]}"}, {"seed", "9"},
       {"name", "other"}, {"duration", "3.5"}},
      {{"robot.initial_q", "auto"}, {"robot.limits.jerk", "[1, 2, 3, 4, 5, 6, 7]"},
       {"robot.joint_friction", "0.25"}, {"path.type", "circle"}, {"path.radius", "0.004"},
       {"path.points", "null"}},
      {{"path.type", "helix"}, {"path.pitch", "0.002"}, {"path.turns", "1.5"},
       {"mode", "kinematic"}, {"path.points", "null"}},
      {{"path.frame", "world"}, {"path.corner_radius", "0.001"},
       {"path.points", "[[0.55, 0, 0.25], [0.55, 0, 0.24], [0.56, 0, 0.23]]"}},
  };
  std::filesystem::create_directories("/tmp/m");  // robot.package_path: [m], beside /tmp/t.yaml
  for (const auto& overrides : cases) {
    SCOPED_TRACE(overrides.front().key);
    // path.points: null leaves the minimal file's points out of a generated path
    std::vector<ParamOverride> o;
    for (const ParamOverride& p : overrides) {
      if (p.key != "path.points" || p.value != "null") o.push_back(p);
    }
    const std::string base = o.size() == overrides.size()
                                 ? std::string(kMinimal)
                                 : std::string("name: t\npath: {}\n");
    const Scenario a = loadScenarioFromString(base, "/tmp/t.yaml", o);
    const Scenario b = loadScenarioFromString(toYaml(a), "/tmp/back.yaml");
    EXPECT_EQ(body(toYaml(a)), body(toYaml(b)));
    EXPECT_EQ(a.robot.initial_q_auto, b.robot.initial_q_auto);
    EXPECT_EQ(a.robot.jointFriction(7), b.robot.jointFriction(7));
    EXPECT_EQ(a.path.type, b.path.type);
  }
  // a set URDF drops the Panda's defaults that it does not give: auto, limits from the URDF
  const Scenario custom =
      loadScenarioFromString(kMinimal, "/tmp/t.yaml", {{"robot.urdf", "arm.urdf"}});
  EXPECT_TRUE(custom.robot.initial_q_auto);
  EXPECT_EQ(custom.robot.acceleration_limits.size(), 0);
  EXPECT_EQ(custom.robot.urdf_resolved, "/tmp/arm.urdf");
  EXPECT_EQ(toYaml(custom).find("acceleration:"), std::string::npos);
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
