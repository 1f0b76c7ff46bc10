// The scenario settings that are declared once, in a table: key, unit, default, range and doc
// line. Loading, validation, the scenario as YAML and the docs' key table are derived from it.
#pragma once

#include <string>
#include <vector>

namespace rcmsim::scenario {

/// One setting as plain text (docs/scenario-format.md's table, `tools`, tests).
struct SettingInfo {
  std::string key;           ///< full key, e.g. "control.lambda"
  std::string unit;          ///< SI unit ("" dimensionless, or an enum/integer)
  std::string default_text;  ///< the default as YAML writes it ("10", "enforce")
  std::string range;         ///< what it must be, from its rules ("> 0; |x|*control.period <= 2")
  std::string doc;           ///< one line: what it is
};

/// Every setting declared in a table, in the order the scenario YAML writes them: the sections
/// kinematic, control, physics, tool, trocar, watchdog, output, sensing, disturbance and expect.
/// The top-level keys, `robot` and `path` still have their own hand-written loader, checks and
/// YAML.
std::vector<SettingInfo> settingsTable();
/// The sections of settingsTable(), in its order.
std::vector<std::string> settingsSections();

/// The markdown key table of one section ("control", "output.free_camera" rows included), as docs/scenario-format.md
/// holds it between `<!-- settings:SECTION -->` and `<!-- /settings -->` (a test compares them).
std::string settingsMarkdown(const std::string& section);

}  // namespace rcmsim::scenario
