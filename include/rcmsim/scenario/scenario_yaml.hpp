// A scenario as loaded, every default included, written back as YAML (the run's record).
#pragma once

#include <string>

#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::scenario {

/// The YAML text of `s` with every key and its value as the run uses it: defaults filled in,
/// --param overrides applied, augmented gains as used (-beta and lambda when not set), a csv
/// path's file as the absolute path that was read. Numbers are written in their shortest form
/// that reads back to the same double, so loadScenarioFromString(toYaml(s)) gives a scenario
/// whose toYaml() is the same text (tested). Comments give the units.
std::string toYaml(const Scenario& s);

}  // namespace rcmsim::scenario
