// Shared set-up of the continuum tests: the real verification case and its real hex mesh,
// at reduced sizes through --set style overrides.
#pragma once

#include "continuum/continuum_run.hpp"
#include "continuum/explicit_solver.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/run/driver.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sb::continuum::testing {

inline std::filesystem::path cache_dir() {
  return std::filesystem::path(SB_BINARY_DIR) / "test-cache" / "continuum";
}

inline std::filesystem::path confined_bar_case() {
  return std::filesystem::path(SB_SOURCE_DIR) / "cases" / "verification" / "confined_bar.toml";
}

/// Overrides for a narrower confined bar (rollers keep it in uniaxial strain whatever the width),
/// with gauge disks that fit inside it.
inline std::vector<std::string> narrow_bar(double width_mm, double mesh_mm, int degree = 1) {
  const std::string r = std::to_string(0.45 * width_mm) + " mm\"";
  std::vector<std::string> o{"geometry.parameters.width=\"" + std::to_string(width_mm) + " mm\"",
                             "continuum.mesh_size=\"" + std::to_string(mesh_mm) + " mm\"",
                             "continuum.degree=" + std::to_string(degree),
                             "gauges.gauge1.radius=\"" + r, "gauges.gauge2.radius=\"" + r};
  return o;
}

inline sb::Scene confined_bar(const std::vector<std::string>& overrides) {
  return sb::load_scene(confined_bar_case(), overrides, cache_dir());
}

inline sb::Mesh hex_mesh(const sb::Scene& scene) {
  return sb::generate_mesh(scene.geometry, scene.geometry_parameters, scene.continuum.mesh_size,
                           sb::MeshKind::hexahedral, cache_dir());
}

/// A solver set up on the scene's hex mesh (one MPI rank, no output).
inline std::unique_ptr<Solver> set_up(const sb::Scene& scene) {
  ensure_mpi();
  SolverOptions options;
  options.comm = MPI_COMM_SELF;
  auto solver = make_solver(scene, options);
  solver->setup(hex_mesh(scene));
  return solver;
}

/// Runs a set-up solver to the scene's end through the one driver (no files, no progress line).
inline sb::MethodResult run(Solver& solver, const sb::Scene& scene) {
  return sb::run_model(solver, sb::run_settings(scene, sb::RunContext{}));
}

} // namespace sb::continuum::testing
