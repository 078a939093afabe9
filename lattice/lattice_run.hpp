// Entry points the CLI calls for the lattice method (DLSM).
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/run/method.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace sb::lattice {

/// Builds the lattice of the scene (tet mesh at scene.lattice.particle_size), integrates to
/// scene.end_time and writes ctx.out_dir/gauges.csv (streamed, a row at least every
/// scene.output.gauge_interval) and, when scene.output.snapshot_interval > 0,
/// ctx.out_dir/fields/lattice_*.vtu with lattice.pvd. Returns the gauge record and a summary
/// (sizes, dt, steps, wall time, measured vs card elastic constants, energy balance, contact,
/// porosity, damage). Throws InputError for bad settings, RunError on instability.
MethodResult run(const Scene& scene, const RunContext& ctx);

/// Sizes of the lattice the scene would run (particles, bonds per body, dt) without running it,
/// for `shockbench check`.
/// Resolves every body's lattice law from its card as run() will (throws InputError naming the
/// body and the card key) and checks the particle size against the bodies, without building the
/// lattice; returns the warnings (lattice_checks.hpp).
std::vector<std::string> validate(const Scene& scene);

nlohmann::json describe(const Scene& scene, const std::filesystem::path& cache_dir);

/// The lines `check` prints for the lattice: sizes after porosity, the time step (and in contact),
/// the step estimate and, per body, the elastic constants the lattice has beside the card's.
std::string describe_text(const Scene& scene, const std::filesystem::path& cache_dir);

} // namespace sb::lattice
