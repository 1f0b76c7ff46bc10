// A `--param key=value` override, applied to a scenario's YAML before validation.
#pragma once

#include <string>

namespace rcmsim::scenario {

/// One override: `key` is a key path such as "control.beta" or "robot.initial_q[3]", `value` is
/// YAML text (a scalar such as "-5", or a flow sequence such as "[0, 0, 1]").
struct ParamOverride {
  std::string key;
  std::string value;
};

/// Splits "key=value" at the first '=' (whitespace around both parts is trimmed); throws
/// ScenarioError with file "--param" when there is no '=' or the key is empty.
ParamOverride parseParamOverride(const std::string& key_equals_value);

}  // namespace rcmsim::scenario
