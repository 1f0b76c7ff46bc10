#include "rcmsim/scenario/param_override.hpp"

#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

ParamOverride parseParamOverride(const std::string& key_equals_value) {
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos) {
    throw ScenarioError("--param", "", "'" + key_equals_value + "' must have the form key=value");
  }
  ParamOverride o{trim(key_equals_value.substr(0, eq)), trim(key_equals_value.substr(eq + 1))};
  if (o.key.empty()) {
    throw ScenarioError("--param", "", "'" + key_equals_value + "' has an empty key");
  }
  return o;
}

}  // namespace rcmsim::scenario
