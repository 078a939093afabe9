// What each ingredient of the linear-spring network gives: the headline lattice, normal springs
// only, one thread, stepped side by side in one process by
//  - the fused 3n pass (linear_normal_spring_forces: one sweep over the bonds in storage order,
//    each force added to both ends, i's share in registers) plus a separate kick-drift loop:
//    what Solver::step ran before LinearSpringNetwork;
//  - LinearSpringNetwork (records, 28-byte bonds, fused kick-drift, SIMD) with blocks of B
//    particles whose rows are taken by length: B = 1 keeps the storage order (a row-end branch
//    per row), larger B groups more rows of one length.
// Each starts from the same smooth velocity field (Solver::start); the final displacements are
// compared to the 3n pass's. Figures: ms per step, ns per bond and step, ratio to the 3n pass;
// variants are interleaved and each figure is its best of `rounds` (the machine may be shared).
//
// usage: normal_spring_layouts [CASE] [steps=40] [rounds=5]
#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/linear_spring_network.hpp"
#include "workbench/input/case_file.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The 3n path: forces by the fused pass, then v += dt f/m, u += dt v (constant dt).
double run_3n(const Lattice& L, const Solver& start, int steps, std::vector<double>& u) {
  const std::size_t n = L.particle_count();
  u = start.displacement();
  std::vector<double> v = start.velocity(), f = start.force(), scratch;
  const double dt = start.dt();
  const double t0 = now();
  for (int k = 0; k < steps; ++k) {
    for (std::size_t p = 0; p < n; ++p) {
      const double c = dt / L.particles.mass[p];
      for (int a = 0; a < 3; ++a) {
        v[3 * p + a] += c * f[3 * p + a];
        u[3 * p + a] += dt * v[3 * p + a];
      }
    }
    linear_normal_spring_forces(L, u.data(), f.data(), scratch, 1);
  }
  return now() - t0;
}

double run_network(const Lattice& L, int block, const Solver& start, int steps,
                   std::vector<double>& u) {
  LinearSpringNetwork net(L, block);
  net.load(start.displacement().data(), start.velocity().data(), start.force().data());
  const double dt = start.dt();
  const double t0 = now();
  for (int k = 0; k < steps; ++k)
    net.step(dt, dt);
  const double t = now() - t0;
  u.resize(3 * L.particle_count());
  std::vector<double> v(u.size()), f(u.size());
  net.store(u.data(), v.data(), f.data());
  return t;
}

} // namespace

int main(int argc, char** argv) {
  const std::string case_file =
      argc > 1 && *argv[1] ? argv[1] : SB_SOURCE_DIR "/cases/zhao2021/lgg_385.toml";
  const int steps = argc > 2 ? std::atoi(argv[2]) : 40, rounds = argc > 3 ? std::atoi(argv[3]) : 5;
  const auto cache = default_cache_dir();
  const Scene scene = load_scene(case_file, {}, cache);
  const SceneModel model = build_scene_model(scene, cache, 1);
  const Lattice& L = model.lattice;
  const long n = static_cast<long>(L.particle_count()), nb = static_cast<long>(L.bond_count());
  SolverSettings ns = model.settings;
  ns.shear_form = ShearForm::none;
  ns.contact = false;
  ns.damping = 0;
  ns.threads = 1;
  // A smooth field that strains the springs (0.1 m/s, 6 mm wavelength).
  std::vector<double> v0(3 * n);
  for (long p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) {
      const double* X = &L.particles.position[3 * p];
      v0[3 * p + a] =
          0.1 * std::sin(1047.2 * X[(a + 1) % 3] + a) * std::cos(1047.2 * X[(a + 2) % 3]);
    }
  Solver start(
      L,
      make_bond_groups(L, std::vector<std::string>(model.laws.size(), "elastic"), model.parameters),
      {}, ns);
  start.start(v0);
  std::printf("case %s: %ld particles, %ld bonds, %d steps a run, best of %d interleaved rounds\n",
              case_file.c_str(), n, nb, steps, rounds);

  struct Variant {
    std::string name;
    int block; // 0: the 3n pass
    double best = 1e300;
    std::vector<double> u = {};
  };
  std::vector<Variant> variants{{"3n fused pass", 0}};
  for (int b : {1, 64, 128, 256, 512, 1024})
    variants.push_back({"network, block " + std::to_string(b), b});
  for (int r = 0; r < rounds; ++r)
    for (Variant& v : variants) {
      const double t =
          v.block == 0 ? run_3n(L, start, steps, v.u) : run_network(L, v.block, start, steps, v.u);
      v.best = std::min(v.best, t / steps);
    }
  const Variant& base = variants[0];
  double umax = 0;
  for (double x : base.u)
    umax = std::max(umax, std::abs(x));
  for (const Variant& v : variants) {
    double d = 0;
    for (std::size_t k = 0; k < v.u.size(); ++k)
      d = std::max(d, std::abs(v.u[k] - base.u[k]));
    std::printf("%-22s %7.3f ms/step  %5.2f ns/bond  %5.2fx  (final u: max diff %.2g of max |u|)\n",
                v.name.c_str(), v.best * 1e3, v.best * 1e9 / nb, base.best / v.best, d / umax);
  }
  return 0;
}
