// The scenario settings that are declared once, in a table: key, unit, default, range and doc
// line. Loading, validation, the scenario as YAML and the docs' key table are derived from it.
#pragma once

#include <string>
#include <vector>

namespace rcmsim::scenario {

/// One setting as plain text (docs/scenario-format.md's table, `tools`, tests).
struct SettingInfo {
  std::string section;       ///< "control", ...; "top-level" for name, mode, duration and seed
  std::string key;           ///< full key, e.g. "control.lambda"
  std::string unit;          ///< SI unit ("" dimensionless, or an enum/integer)
  std::string default_text;  ///< the default as YAML writes it ("10", "enforce")
  std::string range;         ///< what it must be, from its rules ("> 0; |x|*control.period <= 2")
  std::string doc;           ///< one line: what it is
  bool default_is_value{true};  ///< default_text is a YAML value (not "`-beta`", "unset", ...)
  bool per_joint{false};        ///< a list of one value per arm joint, the range for each
  int components{1};            ///< 3 for a vector [x, y, z], the range for each component
};

/// Every setting of a scenario file, declared in a table: the top-level keys, then the sections
/// kinematic, control, physics, robot, tool, trocar, path, watchdog, output, sensing, disturbance
/// and expect.
std::vector<SettingInfo> settingsTable();
/// The sections of settingsTable(), in its order.
std::vector<std::string> settingsSections();

/// The markdown key table of one section ("control", its "free_camera.*" rows included;
/// "top-level"), as docs/scenario-format.md
/// holds it between `<!-- settings:SECTION -->` and `<!-- /settings -->` (a test compares them).
std::string settingsMarkdown(const std::string& section);

}  // namespace rcmsim::scenario
