// Checks of a loaded scene that no single key can make: bodies that overlap or touch, method sizes
// against the bodies they must resolve. Refusals throw InputError (load_scene calls
// refuse_impossible_scene); warnings are lines that `check` prints and `run` prints before it
// starts and keeps in summary.json.
#pragma once

#include "workbench/input/scene.hpp"

#include <string>
#include <vector>

namespace sb {

/// A size above a body's smallest dimension / kResolutionWarnRatio gets a warning.
constexpr double kResolutionWarnRatio = 3.0;

/// Throws InputError when the flyer overlaps or touches another body (the gap must be > 0: a
/// shared or overlapping face would bond the flyer to the specimen or mesh them into one).
void refuse_impossible_scene(const Scene& s);

/// A method's size (`key` = "lattice.particle_size" = `size`, m) against the bodies: throws
/// InputError when it is larger than a body's smallest dimension; returns a warning for each body
/// it resolves with fewer than kResolutionWarnRatio sizes. `what`: "particles" | "cells".
std::vector<std::string> resolution_warnings(const Scene& s, const std::string& key, double size,
                                             const std::string& what);

} // namespace sb
