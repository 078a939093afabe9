// The figures a lattice run reports in summary.json (and `describe` for `shockbench check`).
#pragma once

#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/input/scene.hpp"

#include <nlohmann/json.hpp>

namespace sb::lattice {

/// Sizes, bodies (particles, bonds, law, card and measured E, nu, M_zz, Eq. 7 alpha), strain
/// stencil diagnostics, porosity, gauges: everything known before the run.
nlohmann::json describe_model(const Scene& scene, const SceneModel& model, int threads);

/// Time step figures of a solver (dt, bound, safety, critical particle).
nlohmann::json time_step_json(const Solver& solver);

nlohmann::json energy_json(const EnergyBalance& e);

} // namespace sb::lattice
