// The two multi-body shear forms side by side (issue 3): energy of an undamped elastic lattice
// (the 6 mm cube of 1 mm gmsh tets, random initial velocities, no contact, no damping) over 10^4
// steps, at dt = 1/3 of the stable step (2 / omega_max, omega_max by power iteration on
// M^-1/2 K M^-1/2 of the conservative form) and at 1/3 of the Gershgorin step the runs use.
//
// usage: lattice_shear_forms [steps=10000]
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace sb;
using namespace sb::lattice;

namespace {

Lattice cube(double nu) {
  const Mesh mesh =
      generate_mesh(std::filesystem::path(SB_SOURCE_DIR) / "tests/lattice/data/box.geo",
                    {{"lx", 6}, {"ly", 6}, {"lz", 6}}, 1e-3, MeshKind::tetrahedral, {});
  return build_lattice(mesh, {{"block", 2680, 40e9, nu}}, AlphaMode::local);
}

// Largest eigenvalue of M^-1/2 K M^-1/2 by power iteration (K through the force routine).
double omega_max(const Lattice& L) {
  ElasticOperator K(L, ShearForm::conservative);
  const std::size_t m = K.size();
  std::vector<double> x(m), y(m);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N;
  for (double& v : x)
    v = N(rng);
  double lambda = 0;
  for (int it = 0; it < 300; ++it) {
    double norm = 0;
    for (double v : x)
      norm += v * v;
    norm = std::sqrt(norm);
    for (std::size_t k = 0; k < m; ++k)
      y[k] = x[k] / norm / std::sqrt(L.particles.mass[k / 3]);
    K.apply(y.data(), x.data()); // -K y
    lambda = 0;
    for (std::size_t k = 0; k < m; ++k) {
      x[k] = -x[k] / std::sqrt(L.particles.mass[k / 3]);
      lambda += x[k] * y[k] * std::sqrt(L.particles.mass[k / 3]);
    }
  }
  return std::sqrt(lambda);
}

double growth(double nu, ShearForm form, double dt_fraction_of_gershgorin, long steps) {
  Lattice L = cube(nu);
  const std::size_t n = L.particle_count();
  SolverSettings s;
  s.shear_form = form;
  s.dt_safety = dt_fraction_of_gershgorin;
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> v(3 * n);
  for (double& x : v)
    x = U(rng);
  solver.start(v);
  const double e0 = solver.energy().total();
  try {
    for (long k = 0; k < steps; ++k)
      solver.step();
  } catch (const RunError&) {
    return INFINITY;
  }
  return solver.energy().total() / e0 - 1;
}

} // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 10000;
  std::printf("6 mm cube of 1 mm tets (%zu particles), %ld steps, random velocities\n",
              cube(0.2).particle_count(), steps);
  std::printf("%6s %-13s %22s %22s\n", "nu", "shear form", "dt = 1/3 stable",
              "dt = 1/3 Gershgorin");
  for (double nu : {0.2, 0.31}) {
    const Lattice L = cube(nu);
    const double w = omega_max(L);
    SolverSettings s;
    Lattice copy = L;
    Solver probe(std::move(copy), make_bond_groups(L, {"elastic"}, {LawParameters{}}), {}, s);
    const double ratio = probe.bound().omega_max / w; // Gershgorin / true
    for (ShearForm form : {ShearForm::paper, ShearForm::conservative}) {
      // dt = (1/3) 2 / omega_true = safety x 2 / omega_G  =>  safety = ratio / 3.
      const double g_stable = growth(nu, form, ratio / 3.0, steps);
      const double g_bound = growth(nu, form, 1.0 / 3.0, steps);
      std::printf("%6.2f %-13s %+21.3e%% %+21.3e%%\n", nu, shear_form_name(form), 100 * g_stable,
                  100 * g_bound);
    }
    std::printf("       (omega_max %.4g rad/s; Gershgorin bound %.2f x that)\n", w, ratio);
  }
  return 0;
}
