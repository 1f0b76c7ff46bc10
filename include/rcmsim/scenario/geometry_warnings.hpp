// Warnings about a scenario's geometry that is legal but probably not what was meant: `validate`
// and `run` print them (one line each), and the run goes on.
#pragma once

#include <string>
#include <vector>

#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::scenario {

/// Half the side of the tissue plate the world draws around the incision, in the trocar frame's
/// x and y (m): models/world.xml.in's `tissue_plate` box.
constexpr double kTissuePlateHalfSide = 0.08;

/// The warnings of `s` (a validated scenario), each one line naming the key: a path point
/// across the tissue farther than the plate reaches (`path.points[i]`, `path`), and an incision
/// point below the arm's base (`trocar.position`).
std::vector<std::string> geometryWarnings(const Scenario& s);

}  // namespace rcmsim::scenario
