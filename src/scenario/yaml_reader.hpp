// Private: strict, typed reading of yaml-cpp nodes with one-line errors naming the key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "rcmsim/scenario/param_override.hpp"

namespace rcmsim::scenario::detail {

/// Where the YAML came from and which keys were overridden (for the messages).
struct YamlContext {
  std::string source;
  std::vector<ParamOverride> overrides;

  /// Throws ScenarioError(source, key, message), with the node's line when it came from the file.
  [[noreturn]] void fail(const std::string& key, const std::string& message,
                         const YAML::Node& node = YAML::Node()) const;
};

/// "a" + "b" -> "a.b"; "" + "b" -> "b".
std::string childKey(const std::string& parent, const std::string& child);
/// "a" + 3 -> "a[3]".
std::string indexKey(const std::string& parent, std::size_t i);

/// Requires `node` to be a map whose keys are all in `allowed` and unique; an unknown key is
/// reported with a did-you-mean hint (near miss in this section, or the section it belongs to).
void checkKeys(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
               const std::vector<std::string>& allowed);

/// Typed scalars; NaN/inf, quoted numbers, null and non-scalars are errors.
double readDouble(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
                  const std::string& unit);
int readInt(const YamlContext& ctx, const YAML::Node& node, const std::string& key);
bool readBool(const YamlContext& ctx, const YAML::Node& node, const std::string& key);
std::string readString(const YamlContext& ctx, const YAML::Node& node, const std::string& key);

/// A sequence of exactly `size` numbers (size < 0: any length).
std::vector<double> readNumbers(const YamlContext& ctx, const YAML::Node& node,
                                const std::string& key, const std::string& unit, int size);
Eigen::Vector3d readVector3(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
                            const std::string& unit);

/// A pose {xyz: [x, y, z] (m), rpy: [r, p, y] (rad)}: the keys given replace xyz and rpy.
void readPose(const YamlContext& ctx, const YAML::Node& m, const std::string& key,
              Eigen::Vector3d& xyz, Eigen::Vector3d& rpy);

/// A string that must be one of the names in `choices`, mapped to its value.
template <typename E>
E readEnum(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
           const std::vector<std::pair<std::string, E>>& choices);

/// The message part for a bad enum value: "'x' is not one of a, b (did you mean 'a'?)".
std::string enumMismatch(const std::string& value, const std::vector<std::string>& names);

/// A short description of a node's type for messages ("a map", "null", "the string 'x'").
std::string describe(const YAML::Node& node);

template <typename E>
E readEnum(const YamlContext& ctx, const YAML::Node& node, const std::string& key,
           const std::vector<std::pair<std::string, E>>& choices) {
  const std::string value = readString(ctx, node, key);
  std::vector<std::string> names;
  for (const auto& c : choices) {
    if (c.first == value) return c.second;
    names.push_back(c.first);
  }
  ctx.fail(key, enumMismatch(value, names), node);
}

}  // namespace rcmsim::scenario::detail
