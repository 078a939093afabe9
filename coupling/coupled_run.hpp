// The coupled run as a method of the CLI's table (app/methods.cpp): `shockbench run CASE
// --method coupled` on a case with a [coupling] table (coupled_model.hpp).
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/run/method.hpp"

#include <string>
#include <vector>

namespace sb::coupling {

/// Reads every law both sides need (lattice::validate, continuum::validate: throws InputError
/// naming the key); their warnings are theirs to print.
void validate(const Scene& scene);

MethodResult run(const Scene& scene, const RunContext& ctx);

} // namespace sb::coupling
