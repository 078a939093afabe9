// What the lattice checks before it runs, beyond the case schema: cards whose Poisson ratio the
// conservative shear cannot carry, and the length of the run the time step implies (the contact's
// stiffness included). Each finding is one line; `check` prints them and `run` prints them before
// the time loop and keeps them in summary.json's "warnings".
#pragma once

#include "lattice/lattice_solver.hpp"
#include "workbench/input/scene.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

/// Poisson ratio above which the conservative multi-body shear's stiffness is no longer positive
/// definite (measured: lambda_min ~ 0 at 0.36, < 0 at 0.40; tests/lattice, README).
constexpr double kConservativeShearNuLimit = 0.36;
/// Runs longer than this many steps get a warning with the estimate.
constexpr long kLongRunSteps = 1000000;

/// Steps to the scene's end: at the bonded step until the flyer meets the specimen (gap / v),
/// then at the step the contact allows once every surface particle touches (flush_bound()).
long estimated_steps(const Scene& scene, const Solver& solver);

/// The warnings that need no lattice: nu above the conservative shear's limit, the particle size
/// against the bodies (which throws InputError when it is larger than a body).
std::vector<std::string> scene_warnings(const Scene& scene);

/// A run above kLongRunSteps (with the estimate), or nothing.
std::vector<std::string> run_length_warnings(const Scene& scene, const Solver& solver);

} // namespace sb::lattice
