#include "continuum/continuum_run.hpp"

#include "continuum/explicit_solver.hpp"
#include "continuum/law_registry.hpp"
#include "workbench/input/scene_checks.hpp"
#include "workbench/run/driver.hpp"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <cstdlib>
#include <mpi.h>

namespace sb::continuum {

struct MpiScope::Impl {
  dealii::Utilities::MPI::MPI_InitFinalize mpi;
  Impl(int& argc, char**& argv) : mpi(argc, argv, dealii::numbers::invalid_unsigned_int) {}
};

MpiScope::MpiScope(int& argc, char**& argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
MpiScope::~MpiScope() = default;
int MpiScope::rank() {
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
}
int MpiScope::size() {
  return dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
}

void ensure_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  std::atexit([] {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  });
}

std::vector<std::string> validate(const sb::Scene& scene) {
  const LawContext ctx = law_context(scene);
  for (const auto& b : scene.bodies)
    ContinuumLaws::make(b, ctx); // throws InputError naming the body, the law and the card key
  return sb::resolution_warnings(scene, "continuum.mesh_size", scene.continuum.mesh_size, "cells");
}

std::unique_ptr<Solver> solver_for(const sb::Scene& scene, const sb::RunContext& ctx) {
  ensure_mpi();
  dealii::MultithreadInfo::set_thread_limit(static_cast<unsigned int>(std::max(ctx.threads, 1)));
  SolverOptions options;
  options.out_dir = ctx.out_dir;
  options.threads = ctx.threads;
  options.progress = ctx.progress;
  options.comm = MPI_COMM_WORLD;
  options.cache_dir = ctx.cache_dir;
  return make_solver(scene, options);
}

sb::MethodResult run(const sb::Scene& scene, const sb::Mesh& mesh, const sb::RunContext& ctx) {
  auto solver = solver_for(scene, ctx);
  solver->setup(mesh);
  return sb::run_model(*solver, sb::run_settings(scene, ctx));
}

sb::MethodResult run(const sb::Scene& scene, const sb::RunContext& ctx) {
  auto solver = solver_for(scene, ctx);
  solver->setup();
  return sb::run_model(*solver, sb::run_settings(scene, ctx));
}

} // namespace sb::continuum
