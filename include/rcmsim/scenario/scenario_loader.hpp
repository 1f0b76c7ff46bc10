// Strict YAML loader of scenario files (yaml-cpp stays private to the implementation).
#pragma once

#include <string>
#include <vector>

#include "rcmsim/scenario/param_override.hpp"
#include "rcmsim/scenario/scenario.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {

/// Loads and validates the scenario file at `path`, after applying `overrides` to its YAML tree as
/// YAML values (so an override is type- and range-checked exactly like a file value). Unknown keys
/// (with a did-you-mean hint), wrong types, NaN/inf, out-of-range values and bad paths are errors;
/// throws ScenarioError with a one-line message naming the file and the key path.
Scenario loadScenario(const std::string& path, const std::vector<ParamOverride>& overrides = {});

/// Same as loadScenario() but from YAML text; `source_name` names it in messages, and a csv
/// `path.file` is resolved relative to the folder of `source_name`.
Scenario loadScenarioFromString(const std::string& yaml, const std::string& source_name,
                                const std::vector<ParamOverride>& overrides = {});

}  // namespace rcmsim::scenario
