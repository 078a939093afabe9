// The continuum half of the material-point driver: one body's continuum law at a single
// quadrature point, driven along a homogeneous strain path (workbench/run/material_path.hpp) with
// the same state update the solver's cell kernel calls (no viscosity: a homogeneous state has q =
// 0).
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/material_path.hpp"

#include <vector>

namespace sb::continuum {

/// The curve of `body`'s continuum law along `kind` on `schedule`; laws read their card as the
/// solver does (InputError for a missing parameter). Throws RunError if the law returns a
/// non-finite stress (naming the body and the strain).
std::vector<MaterialSample> drive_material_point(const sb::Body& body, const LawContext& ctx,
                                                 StrainPathKind kind,
                                                 const StrainSchedule& schedule);

} // namespace sb::continuum
