// Private helpers for one-line error messages: number/vector formatting and the override note.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rcmsim/scenario/param_override.hpp"

namespace rcmsim::scenario::detail {

/// Formats a number compactly with up to 10 significant digits ("-3", "0.0001", "nan").
std::string formatNumber(double v);

/// Formats a 3-vector as "(x, y, z)".
std::string formatVector(const Eigen::Vector3d& v);

/// Returns " (set by --param)" when `key` equals or lies under one of the override keys.
std::string overrideNote(const std::vector<ParamOverride>& overrides, const std::string& key);

}  // namespace rcmsim::scenario::detail
