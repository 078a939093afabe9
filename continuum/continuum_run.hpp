// Entry point of the continuum method (what `shockbench run --method continuum` calls).
#pragma once

#include "workbench/geometry/mesh.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/method.hpp"

#include <memory>

namespace sb::continuum {

/// Meshes the scene's geometry as hexahedra at scene.continuum.mesh_size (through the mesh cache
/// in ctx.cache_dir), integrates to scene.end_time, writes ctx.out_dir/gauges.csv (and
/// ctx.out_dir/fields/*.vtu + continuum.pvd when scene.output.snapshot_interval > 0) and returns
/// the gauges with a summary (cells, dofs, dt_s, steps, wall_time_s, energy balance).
/// Runs on every rank of MPI_COMM_WORLD (initialising MPI if the caller has not).
/// Throws sb::InputError for bad input, sb::RunError when the run goes unstable.
sb::MethodResult run(const sb::Scene& scene, const sb::RunContext& ctx);

/// Reads every body's law from its card as run() will, without meshing: throws InputError for a
/// parameter the law needs and the card lacks, or a mesh size larger than a body (for `check`
/// and before any method runs); returns the warnings (a body resolved by fewer than 3 cells).
std::vector<std::string> validate(const sb::Scene& scene);

/// The same on a mesh the caller already has (tests, benchmarks, hand-made meshes).
sb::MethodResult run(const sb::Scene& scene, const sb::Mesh& mesh, const sb::RunContext& ctx);

class Solver;
/// The solver a run of `scene` uses (MPI started, the run's threads, output folder, progress and
/// mesh cache), not set up.
std::unique_ptr<Solver> solver_for(const sb::Scene& scene, const sb::RunContext& ctx);

/// Initialises MPI (thread level serialized) if nobody has, and finalises it at exit; for
/// callers that build solvers directly (tests, benchmarks) without an MpiScope.
void ensure_mpi();

/// MPI for a whole program: construct one at the top of main() to run under mpirun; without it
/// run() initialises MPI itself on first use (and finalises it at exit).
class MpiScope {
public:
  MpiScope(int& argc, char**& argv);
  ~MpiScope();
  MpiScope(const MpiScope&) = delete;
  MpiScope& operator=(const MpiScope&) = delete;
  static int rank();
  static int size();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sb::continuum
