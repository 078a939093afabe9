// Throughput of the continuum's internal force on the headline mesh (cases/zhao2021/lgg_385.toml,
// plate_impact.geo at h = 1 mm): the matrix-free operator (MatrixFree + FEEvaluation) against the
// textbook FEValues cell loop (same point routine) and the assembled sparse stiffness matvec, for
// FE_Q degree 1 and 2, one thread (figures are per core), with the memory each needs.
//
//   bench/continuum_matrix_free [BUILD_DIR] [h_mm]   (mesh cache in BUILD_DIR/bench-cache;
//                                                     h = 1 mm, the headline's; CI runs h = 4)
//
// The flyer is set up as an ordinary body (no contact pairing), since only the force is timed.
// "scene laws" = the case's laws (copper eos_j2, marble rock, PMMA elastic) with the artificial
// viscosity on, as a run evaluates them; "elastic" = every body linear elastic, the only case an
// assembled matrix can represent. The last line is the matrix-free speed-up over the FEValues loop
// for degree 1 with the scene laws (the rock law).
#include "continuum/continuum_run.hpp"
#include "continuum/explicit_solver.hpp"
#include "continuum/reference_operators.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/input/case_file.hpp"

#include <deal.II/base/multithread_info.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace sb::continuum;
using Clock = std::chrono::steady_clock;

namespace {

/// Seconds per call of f: repeated until at least `min_seconds` have passed (at least once).
double time_per_call(const std::function<void()>& f, double min_seconds = 1.0) {
  f(); // warm-up (first-touch of buffers)
  int calls = 0;
  const auto t0 = Clock::now();
  double elapsed = 0;
  do {
    f();
    ++calls;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  } while (elapsed < min_seconds);
  return elapsed / calls;
}

void fill(DistributedVector& x, double amp) {
  for (const auto i : x.locally_owned_elements())
    x(i) = amp * std::sin(0.37 * double(i)) * std::cos(0.011 * double(i));
}

struct Row {
  double seconds = 0;
  double bytes = 0;
};

void print(const char* what, const Row& r, double dofs) {
  std::printf("  %-28s %9.3f ms/apply  %8.2f MDoF-updates/s/core  %9.1f MB\n", what,
              r.seconds * 1e3, dofs / r.seconds * 1e-6, r.bytes / (1024.0 * 1024.0));
}

} // namespace

int main(int argc, char** argv) {
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::MultithreadInfo::set_thread_limit(1);
  const std::filesystem::path build = argc > 1 ? argv[1] : ".";
  const double h_mm = argc > 2 ? std::atof(argv[2]) : 1.0;
  if (!(h_mm > 0)) {
    std::fprintf(stderr, "continuum_matrix_free: h_mm = '%s': expected a positive size\n", argv[2]);
    return 2;
  }
  const auto cache = build / "bench-cache";
  const auto case_file =
      std::filesystem::path(SB_SOURCE_DIR) / "cases" / "zhao2021" / "lgg_385.toml";
  double ratio_degree1 = 0;
  for (int degree : {1, 2}) {
    for (bool elastic : {false, true}) {
      std::vector<std::string> o{"continuum.degree=" + std::to_string(degree)};
      if (elastic)
        for (const char* b : {"flyer", "marble1", "marble2", "pmma"})
          o.push_back(std::string("bodies.") + b + ".continuum_law=\"elastic\"");
      // The assembled Q2 matrix of the 1 mm mesh would need ~6 GB: degree 2 assembles at 2 mm.
      const bool coarse = elastic && degree == 2 && h_mm < 2;
      o.push_back("continuum.mesh_size=\"" + std::to_string(coarse ? 2.0 : h_mm) + " mm\"");
      sb::Scene scene = sb::load_scene(case_file, o, cache);
      scene.flyer.clear(); // no contact pairing: only the internal force is timed
      const sb::Mesh mesh =
          sb::generate_mesh(scene.geometry, scene.geometry_parameters, scene.continuum.mesh_size,
                            sb::MeshKind::hexahedral, cache);
      SolverOptions options;
      options.comm = MPI_COMM_SELF;
      auto solver = make_solver(scene, options);
      solver->setup(mesh);
      DistributedVector u, v, f;
      for (auto* x : {&u, &v, &f})
        solver->initialize_vector(*x);
      fill(u, 1e-7); // strain ~1e-4: every law in its elastic range, viscosity active (v != 0)
      fill(v, 1.0);
      ForceOptions opt;
      opt.dt = solver->dt();
      const double dofs = solver->dof_handler().n_dofs();
      std::printf("degree %d, %s, h = %g mm: %u cells, %.0f DoFs\n", degree,
                  elastic ? "elastic" : "scene laws (eos_j2, rock, elastic; viscosity on)",
                  coarse ? 2.0 : h_mm, solver->dof_handler().get_triangulation().n_active_cells(),
                  dofs);
      Row mf{time_per_call([&] { solver->internal_force(u, v, f, opt); }),
             double(solver->memory_bytes())};
      print("matrix-free", mf, dofs);
      Row fe{time_per_call(
                 [&] {
                   fevalues_internal_force(solver->mapping(), solver->dof_handler(),
                                           solver->model(), u, v, f, opt);
                 },
                 0.5),
             double(solver->model().state_bytes())};
      print("FEValues loop", fe, dofs);
      if (elastic) {
        AssembledStiffness K;
        const auto t0 = Clock::now();
        K.assemble(solver->mapping(), solver->dof_handler(), solver->model());
        const double assembly = std::chrono::duration<double>(Clock::now() - t0).count();
        dealii::Vector<double> us, fs;
        copy_to_serial(u, us);
        fs.reinit(us.size());
        Row mat{time_per_call([&] { K.vmult(fs, us); }), double(K.memory_bytes())};
        print("assembled matvec", mat, dofs);
        std::printf("  (assembly %.2f s, %zu nonzeros)\n", assembly, K.n_nonzero());
      }
      std::printf("  matrix-free / FEValues loop: %.1fx\n", fe.seconds / mf.seconds);
      if (degree == 1 && !elastic) ratio_degree1 = fe.seconds / mf.seconds;
    }
  }
  std::printf("matrix-free: %.1fx FEValues loop\n", ratio_degree1);
  return 0;
}
