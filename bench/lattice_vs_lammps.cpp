// Our normal-spring kernel against LAMMPS on the same system, one core each.
//
// The headline lattice (default: cases/zhao2021/lgg_385.toml) is exported to LAMMPS as a pure
// bond network: same particles (reference positions, m), bonds, masses, dt, step count and
// initial velocities (the case's: flyer at the impact velocity). Normal springs only, no
// contact and no rollers on either side (the flyer and the specimen are separate components of
// the bond graph, so in this run nothing couples them), no damping. Both are timed over the same
// steps; bond-updates/s = bonds x steps / loop wall seconds (LAMMPS's "Loop time", our
// steady_clock around the step loop). The full DLSM (the case's laws, shear form and contact)
// runs the same steps with its own dt for reference.
//
// Representation choices (LAMMPS 20220106, Debian package):
//  - per-atom mass: atom_style bond only has per-type masses, and one atom type per particle
//    is impossible (pair/neighbour arrays are ntypes^2). We use `atom_style hybrid bond sphere`
//    with diameter 0: LAMMPS then stores the data-file "density" as the per-atom mass rmass,
//    which fix nve and compute ke use. Exact masses, no grouping.
//  - per-bond k_n and l: one bond type per bond ("Bond Coeffs" section, K = k_n / 2 because
//    LAMMPS's harmonic energy is K (r - r0)^2, r0 = l). bond_style harmonic stores two doubles
//    per type, so ~10^6 types cost ~16 MB and nothing scales with ntypes^2. Exact, no grouping.
//  - no pairs: pair_style zero (cutoff = longest bond; it computes nothing), special_bonds 1 1 1,
//    neigh_modify once yes (neighbour and bond lists built once), fixed box padded by the
//    flight distance, atom sorting off.
// Physics difference: LAMMPS's harmonic bond is geometrically exact (|r| - r0), ours is the
// small-displacement form (u_j - u_i).n; time integration is the same on positions (velocity
// Verlet and leapfrog give identical positions for the same v_{1/2}).
//
// Cross-check (after the timed run, in the same LAMMPS input): (1) the final positions against
// X + u of our run; (2) a short second segment started from a smooth transverse velocity field
// (0.1 m/s amplitude, set by an atom-style variable in LAMMPS and the same formula here) that
// actually strains the springs: relative RMS difference of the displacements of that segment
// (it scales with the amplitude: the geometric nonlinearity of LAMMPS's |r| - r0).
//
// Timing on a shared machine: the timed runs alternate, LAMMPS (a process of its own) then ours,
// `repeats` times, and the best loop time of each side is compared; every loop time is printed.
//
// On 2 cores: the full DLSM on 2 threads against LAMMPS on 2 MPI ranks (the same input),
// alternating, best of each. The last line is the full DLSM against LAMMPS per core.
//
// usage: lattice_vs_lammps BUILD_DIR [CASE] [steps=case end time / dt]
#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/input/case_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;
namespace fs = std::filesystem;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class T> std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

struct LatticeBytes {
  std::size_t particles, bonds, adjacency, stencil, boundary;
  std::size_t total() const { return particles + bonds + adjacency + stencil + boundary; }
};

LatticeBytes lattice_bytes(const Lattice& L) {
  const auto& P = L.particles;
  const auto& B = L.bonds;
  const auto& A = L.adjacency;
  return {bytes(P.position) + bytes(P.mass) + bytes(P.volume) + bytes(P.body) + bytes(P.component) +
              bytes(P.mesh_node) + bytes(P.on_surface),
          bytes(B.i) + bytes(B.j) + bytes(B.kn) + bytes(B.ks) + bytes(B.body) + bytes(B.geometry),
          bytes(A.row) + bytes(A.neighbour) + bytes(A.bond),
          bytes(L.stencil.grad) + bytes(L.stencil.grad_reverse) + bytes(L.stencil.grad_sum) +
              bytes(L.stencil.rank_deficient),
          bytes(L.boundary.vertex) + bytes(L.boundary.normal)};
}

// The transverse check field: v_a = A sin(k c1 + a) cos(k c2 + 0.5 a), c1, c2 the two axes
// other than the impact axis (unchanged by the flyer's flight).
constexpr double check_amplitude = 0.1;   // m/s
constexpr double check_wavelength = 6e-3; // m

struct Run {
  double seconds = 0;
  std::vector<double> u;
  LatticeBytes lattice{}; // the solver's lattice (what its configuration keeps)
  std::size_t state = 0;  // its integrator state
};

Run run_ours(const Lattice& L, const std::vector<std::string>& laws,
             const std::vector<LawParameters>& params, const RollerConstraints& rollers,
             const SolverSettings& s, const std::vector<double>& v0, long steps, double* dt,
             double* ke) {
  Solver solver(L, make_bond_groups(L, laws, params), rollers, s);
  // As a run does: the sweeps store the per-bond forces of the gauges' bonds alone (a few
  // hundred of the headline's 634 000; none here).
  solver.record_bond_forces({});
  solver.start(v0);
  const double t0 = now();
  for (long k = 0; k < steps; ++k)
    solver.step();
  Run r{now() - t0, solver.displacement(), lattice_bytes(solver.lattice()), solver.state_bytes()};
  if (dt) *dt = solver.dt();
  if (ke) *ke = solver.energy().kinetic;
  return r;
}

// Reads a write_dump "id x y z" file sorted by id.
std::vector<double> read_dump(const fs::path& file, std::size_t n) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  std::vector<double> x(3 * n, NAN);
  long id;
  double a, b, c;
  while (in >> id >> a >> b >> c)
    if (id >= 1 && static_cast<std::size_t>(id) <= n) {
      x[3 * (id - 1)] = a;
      x[3 * (id - 1) + 1] = b;
      x[3 * (id - 1) + 2] = c;
    }
  return x;
}

// Relative RMS and max difference of two displacement fields (relative to the RMS of `ref`).
void compare(const char* what, const std::vector<double>& ours, const std::vector<double>& ref) {
  double d2 = 0, r2 = 0, dmax = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double d = ours[k] - ref[k];
    d2 += d * d;
    r2 += ref[k] * ref[k];
    dmax = std::max(dmax, std::abs(d));
  }
  const double rms = std::sqrt(r2 / ref.size());
  std::printf("check %-52s rms |u| %.4g m, rel. rms diff %.3g, max diff %.3g m\n", what, rms,
              std::sqrt(d2 / ref.size()) / rms, dmax);
}

// What the bench reads from a LAMMPS log: the first run's loop time, its Bond time, CPU share,
// memory and the kinetic energy at its last step.
struct LammpsLog {
  double loop = 0, bond_time = 0, cpu_pct = 0, mb = 0, ke = NAN;
};

// `ranks` > 1: LAMMPS's own parallelism, MPI ranks (Debian's LAMMPS has no OPENMP package, so
// `-sf omp -pk omp 2` is not available).
LammpsLog run_lammps(const fs::path& dir, const std::string& input, long steps, int ranks = 1) {
  const std::string mpi =
      ranks > 1 ? fmt::format("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpiexec "
                              "--oversubscribe -np {} ",
                              ranks)
                : std::string();
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 " + mpi + "lmp -in " +
                          input + " -log log.lammps -screen none 2> lmp.stderr";
  LammpsLog r;
  if (std::system(cmd.c_str()) != 0) return r;
  std::ifstream log(dir / "log.lammps");
  std::string line;
  int loops = 0, tables = 0;
  bool thermo = false;
  while (std::getline(log, line)) {
    double x;
    if (std::sscanf(line.c_str(), "Loop time of %lf", &x) == 1 && loops++ == 0) r.loop = x;
    if (loops == 1 && tables == 0 && std::sscanf(line.c_str(), "%lf%% CPU use", &x) == 1)
      r.cpu_pct = x;
    if (line.rfind("Bond ", 0) == 0 && line.find('|') != std::string::npos && tables++ == 0) {
      std::istringstream s(line.substr(line.find('|') + 1));
      char bar;
      double mn;
      s >> mn >> bar >> r.bond_time;
    }
    if (r.mb == 0 &&
        std::sscanf(line.c_str(), "Per MPI rank memory allocation (min/avg/max) = %*f | %lf", &x) ==
            1)
      r.mb = x;
    if (line.find("Step") != std::string::npos && line.find("KinEng") != std::string::npos)
      thermo = loops == 0;
    else if (thermo && loops == 0) {
      long st;
      if (std::sscanf(line.c_str(), "%ld %lf", &st, &x) == 2 && st == steps) r.ke = x;
    }
  }
  return r;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lattice_vs_lammps BUILD_DIR [CASE] [steps]\n");
    return 2;
  }
  const fs::path build_dir = argv[1];
  const fs::path case_file = argc > 2 && *argv[2]
                                 ? fs::path(argv[2])
                                 : fs::path(SB_SOURCE_DIR "/cases/zhao2021/lgg_385.toml");
  const double wall0 = now();
  const fs::path cache = default_cache_dir();
  const Scene scene = load_scene(case_file, {}, cache);
  const SceneModel model = build_scene_model(scene, cache, 1);
  const Lattice& L = model.lattice;
  const std::size_t n = L.particle_count(), nb = L.bond_count();

  // Normal springs only: every body elastic, shear off, contact off, no rollers, no damping.
  SolverSettings ns = model.settings;
  ns.shear_form = ShearForm::none;
  ns.contact = false;
  ns.damping = 0;
  ns.threads = 1;
  const std::vector<std::string> elastic(model.laws.size(), "elastic");
  double dt = 0;
  {
    Solver probe(L, make_bond_groups(L, elastic, model.parameters), {}, ns);
    dt = probe.dt();
  }
  const long steps = argc > 3 ? std::atol(argv[3])
                              : static_cast<long>(std::ceil(scene.end_time / dt * (1 - 1e-12)));
  const long check_steps = 100;
  const int repeats = 3; // timed runs on each side; the best of each is compared
  double vmax = 0;
  int axis = 2;
  for (std::size_t p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a)
      if (std::abs(model.initial_velocity[3 * p + a]) > vmax) {
        vmax = std::abs(model.initial_velocity[3 * p + a]);
        axis = a;
      }
  const int c1 = (axis + 1) % 3, c2 = (axis + 2) % 3;
  const double kw = 2 * M_PI / check_wavelength;
  double lmax = 0;
  for (std::size_t b = 0; b < L.bond_count(); ++b)
    lmax = std::max(lmax, L.bonds.length(b));
  std::printf("case %s\nlattice: %zu particles, %zu bonds (%.2f per particle), dt %.6g s, %ld "
              "steps (%.4g us), one thread\n",
              case_file.string().c_str(), n, nb, 2.0 * nb / n, dt, steps, steps * dt * 1e6);

  // ---- export (Atoms, hybrid bond sphere: id type x y z molecule diameter=0 density=mass) ----
  const fs::path dir = build_dir / "lammps_export";
  const char* ax[3] = {"x", "y", "z"};
  fs::create_directories(dir);
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t p = 0; p < n; ++p)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], L.particles.position[3 * p + a]);
        hi[a] = std::max(hi[a], L.particles.position[3 * p + a]);
      }
    const double pad =
        vmax * dt * (steps + check_steps) + 10 * check_amplitude * check_steps * dt + 2 * lmax;
    std::FILE* f = std::fopen((dir / "data.lattice").c_str(), "w");
    std::fprintf(f,
                 "shockbench lattice %s\n\n%zu atoms\n%zu bonds\n1 atom types\n%zu bond types\n\n",
                 case_file.filename().string().c_str(), n, nb, nb);
    for (int a = 0; a < 3; ++a)
      std::fprintf(f, "%.17g %.17g %slo %shi\n", lo[a] - pad, hi[a] + pad, ax[a], ax[a]);
    std::fprintf(f, "\nBond Coeffs # harmonic: K = k_n/2, r0 = l\n\n");
    // r0 from the double positions (the stored l is float): LAMMPS's springs start unstressed.
    const auto& X = L.particles.position;
    for (std::size_t b = 0; b < nb; ++b)
      std::fprintf(f, "%zu %.17g %.17g\n", b + 1, 0.5 * L.bonds.kn[b],
                   reference_bond(X, L.bonds.i[b], L.bonds.j[b]).l);
    std::fprintf(f, "\nAtoms # hybrid\n\n");
    for (std::size_t p = 0; p < n; ++p)
      std::fprintf(f, "%zu 1 %.17g %.17g %.17g %d 0 %.17g\n", p + 1, X[3 * p], X[3 * p + 1],
                   X[3 * p + 2], L.particles.component[p] + 1, L.particles.mass[p]);
    std::fprintf(f, "\nVelocities\n\n");
    const auto& V = model.initial_velocity;
    for (std::size_t p = 0; p < n; ++p)
      std::fprintf(f, "%zu %.17g %.17g %.17g 0 0 0\n", p + 1, V[3 * p], V[3 * p + 1], V[3 * p + 2]);
    std::fprintf(f, "\nBonds\n\n");
    for (std::size_t b = 0; b < nb; ++b)
      std::fprintf(f, "%zu %zu %d %d\n", b + 1, b + 1, L.bonds.i[b] + 1, L.bonds.j[b] + 1);
    std::fclose(f);

    // The same set-up for both inputs: in.lattice (timed run, then the cross-check segments)
    // and in.timing (the timed run only, for the repeats).
    const std::string setup =
        fmt::format("# generated by bench/lattice_vs_lammps: normal springs only, no contact\n"
                    "units si\natom_style hybrid bond sphere\nboundary f f f\n"
                    "atom_modify map array sort 0 0\n"
                    "bond_style harmonic\nspecial_bonds lj/coul 1 1 1\n"
                    "pair_style zero {:.6g}\nread_data data.lattice\npair_coeff * *\n"
                    "neighbor {:.6g} bin\nneigh_modify once yes\ncomm_modify cutoff {:.6g}\n"
                    "fix 1 all nve\ntimestep {:.17g}\n"
                    "thermo_style custom step ke\nthermo_modify format float %.17g\nthermo 0\n"
                    "run {}\n",
                    lmax, 0.1 * lmax, 2 * lmax, dt, steps);
    std::ofstream(dir / "in.timing") << setup;
    std::ofstream in(dir / "in.lattice");
    in << setup << "write_dump all custom final.dump id x y z modify sort id format float %.17g\n";
    for (int a = 0; a < 3; ++a)
      in << fmt::format("variable v{} atom {:.17g}*sin({:.17g}*{}+{})*cos({:.17g}*{}+{})\n", ax[a],
                        check_amplitude, kw, ax[c1], a, kw, ax[c2], 0.5 * a);
    in << fmt::format("velocity all set v_vx v_vy v_vz units box\nrun {}\n", check_steps)
       << "write_dump all custom check.dump id x y z modify sort id format float %.17g\n";
  }
  std::printf("exported %s/{data.lattice,in.lattice,in.timing}: %zu bond types (one per bond), "
              "per-atom mass (hybrid bond sphere)\n",
              dir.string().c_str(), nb);

  // ---- timed runs, alternating: LAMMPS (its own process), then ours, `repeats` times ----
  // Pairs close in time see the same load on this shared machine; the ratio of the best loop
  // times is reported, and every loop time is printed.
  LammpsLog first;
  double lammps_wall = 0, ke_ours = 0;
  std::vector<double> lammps_loops, our_loops;
  Run normal;
  for (int r = 0; r < repeats; ++r) {
    const double l0 = now();
    const LammpsLog log = run_lammps(dir, r == 0 ? "in.lattice" : "in.timing", steps);
    if (r == 0) first = log, lammps_wall = now() - l0;
    if (log.loop <= 0) {
      std::printf("LAMMPS failed; see %s/log.lammps\n", dir.string().c_str());
      return 1;
    }
    lammps_loops.push_back(log.loop);
    Run ours = run_ours(L, elastic, model.parameters, {}, ns, model.initial_velocity, steps,
                        nullptr, r == 0 ? &ke_ours : nullptr);
    our_loops.push_back(ours.seconds);
    if (r == 0 || ours.seconds < normal.seconds) normal = std::move(ours);
  }
  const double loop = *std::min_element(lammps_loops.begin(), lammps_loops.end());
  const double ke_lammps = first.ke, bond_time = first.bond_time, cpu_pct = first.cpu_pct,
               lammps_mb = first.mb;

  // ---- ours: the full DLSM for reference, and the check segment ----
  double dt_full = 0;
  SolverSettings fs_ = model.settings;
  fs_.threads = 1;
  const Run full = run_ours(L, model.laws, model.parameters, model.rollers, fs_,
                            model.initial_velocity, steps, &dt_full, nullptr);
  // The same on 2 cores: our 2 threads against LAMMPS on 2 MPI ranks, alternating.
  std::vector<double> lammps2_loops, full2_loops;
  SolverSettings fs2 = model.settings;
  fs2.threads = 2;
  for (int r = 0; r < repeats; ++r) {
    const LammpsLog log = run_lammps(dir, "in.timing", steps, 2);
    if (log.loop > 0) lammps2_loops.push_back(log.loop);
    full2_loops.push_back(run_ours(L, model.laws, model.parameters, model.rollers, fs2,
                                   model.initial_velocity, steps, nullptr, nullptr)
                              .seconds);
  }
  std::vector<double> vcheck(3 * n);
  for (std::size_t p = 0; p < n; ++p) {
    const double* X = &L.particles.position[3 * p];
    for (int a = 0; a < 3; ++a)
      vcheck[3 * p + a] =
          check_amplitude * std::sin(kw * X[c1] + a) * std::cos(kw * X[c2] + 0.5 * a);
  }
  const Run chk =
      run_ours(L, elastic, model.parameters, {}, ns, vcheck, check_steps, nullptr, nullptr);

  // ---- cross-check ----
  const std::vector<double> x1 = read_dump(dir / "final.dump", n);
  const std::vector<double> x2 = read_dump(dir / "check.dump", n);
  std::vector<double> u1(3 * n), u2(3 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) {
    u1[k] = x1[k] - L.particles.position[k];
    u2[k] = x2[k] - x1[k];
  }
  compare("timed run: final displacement vs LAMMPS", normal.u, u1);
  compare("strained segment (100 steps, 0.1 m/s field) vs LAMMPS", chk.u, u2);
  std::printf("check kinetic energy at the end: LAMMPS %.10g J (v_n), ours %.10g J "
              "(1/2 m v_{n-1/2}.v_{n+1/2}), rel. diff %.3g\n",
              ke_lammps, ke_ours, std::abs(ke_ours - ke_lammps) / ke_lammps);

  // ---- report ----
  const double updates = static_cast<double>(nb) * steps;
  const double r_lmp = updates / loop, r_ns = updates / normal.seconds,
               r_full = updates / full.seconds;
  const auto list = [](const std::vector<double>& t) {
    std::string s;
    for (double x : t)
      s += fmt::format("{}{:.3f}", s.empty() ? "" : ", ", x);
    return s;
  };
  std::printf("LAMMPS (bond harmonic, fix nve), 1 core  %12.4g bond-updates/s  (best loop %.3f s "
              "of %s; first run: Bond %.3f s, %.1f%% CPU; whole lmp run incl. read %.1f s)\n",
              r_lmp, loop, list(lammps_loops).c_str(), bond_time, cpu_pct, lammps_wall);
  std::printf("ours, normal springs only, 1 thread      %12.4g bond-updates/s  (best loop %.3f s "
              "of %s)\n",
              r_ns, normal.seconds, list(our_loops).c_str());
  std::printf("ours, full DLSM (case laws, %s shear), 1 thread %9.4g bond-updates/s  (loop "
              "%.3f s, dt %.4g s)\n",
              fs_.shear_form == ShearForm::conservative ? "conservative"
              : fs_.shear_form == ShearForm::paper      ? "paper"
                                                        : "no",
              r_full, full.seconds, dt_full);
  // Memory as each solver holds it (vector capacities): the normal-spring run keeps no strain
  // stencil and no per-bond forces (its fused pass needs neither).
  const auto per = [&](std::size_t b) { return double(b) / n; };
  const auto memory = [&](const char* what, const Run& r) {
    const LatticeBytes& lb = r.lattice;
    std::printf("memory %s (B/particle): particles %.0f, bonds %.0f, adjacency %.0f, stencil %.0f, "
                "boundary %.0f, integrator state %.0f = %.0f (law history and contact not "
                "counted)\n",
                what, per(lb.particles), per(lb.bonds), per(lb.adjacency), per(lb.stencil),
                per(lb.boundary), per(r.state), per(lb.total() + r.state));
  };
  memory("normal springs", normal);
  memory("full DLSM", full);
  std::printf("memory: normal springs %.0f B/particle; LAMMPS %.0f B/particle\n",
              per(normal.lattice.total() + normal.state), lammps_mb * 1048576.0 / n);
  std::printf("bench wall time %.1f s\n", now() - wall0);
  std::printf("normal springs: %.2fx LAMMPS per core\n", r_ns / r_lmp);
  const double full2 = *std::min_element(full2_loops.begin(), full2_loops.end());
  if (lammps2_loops.empty()) {
    std::printf("full DLSM, 2 threads: %.4g bond-updates/s (loops %s); LAMMPS on 2 MPI ranks "
                "failed (see %s/log.lammps)\n",
                updates / full2, list(full2_loops).c_str(), dir.string().c_str());
  } else {
    const double loop2 = *std::min_element(lammps2_loops.begin(), lammps2_loops.end());
    std::printf("full DLSM, 2 threads: %.4g bond-updates/s (loops %s) vs LAMMPS on 2 MPI ranks "
                "%.4g (loops %s): %.2fx\n",
                updates / full2, list(full2_loops).c_str(), updates / loop2,
                list(lammps2_loops).c_str(), loop2 / full2);
  }
  // What users run (the case's laws, shear form and contact) against the same LAMMPS loop.
  std::printf("full DLSM: %.2fx LAMMPS harmonic per core\n", r_full / r_lmp);
  return 0;
}
