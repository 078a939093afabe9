// The 4-wide kernels (lattice/vec4.hpp: the strain pass, the multi-body shear gather and the bond
// sweep) against plain scalar sums written here from the formulas, and their AVX2 build against
// their baseline build. Every lane computes the scalar expression in the scalar order and neither
// build contracts to FMA, so all of them must agree bit for bit: the tolerance is zero.
#include "lattice/bond_group.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/strain_sweep.hpp"
#include "lattice/vec4.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sb::lattice {
namespace {

std::vector<double> random_field(std::size_t count, unsigned seed, double scale) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-scale, scale);
  std::vector<double> v(count);
  for (double& x : v)
    x = U(rng);
  return v;
}

// eps_p = sym sum_k (u_k - u_p) (x) g_pk, entry by entry in adjacency order.
std::vector<double> scalar_strains(const Lattice& L, const std::vector<double>& u) {
  const std::size_t n = L.particle_count();
  std::vector<double> e(6 * n);
  for (std::size_t p = 0; p < n; ++p) {
    double G[3][3] = {};
    for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q) {
      const int k = L.adjacency.neighbour[q];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          G[a][b] += (u[3 * k + a] - u[3 * p + a]) * L.stencil.grad[3 * q + b];
    }
    const double v[6] = {G[0][0],
                         G[1][1],
                         G[2][2],
                         0.5 * (G[1][2] + G[2][1]),
                         0.5 * (G[0][2] + G[2][0]),
                         0.5 * (G[0][1] + G[1][0])};
    std::copy(v, v + 6, &e[6 * p]);
  }
  return e;
}

// F_p = H_p sum_k g_pk - sum_k H_k g_kp, H symmetric (xx yy zz yz xz xy).
std::vector<double> scalar_multibody(const Lattice& L, const std::vector<double>& H) {
  const std::size_t n = L.particle_count();
  const auto Hm = [&](std::size_t p, int a, int b) {
    static const int voigt[3][3] = {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}};
    return H[6 * p + voigt[a][b]];
  };
  std::vector<double> f(3 * n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    double F[3] = {0, 0, 0};
    for (int q = L.adjacency.row[p]; q < L.adjacency.row[p + 1]; ++q) {
      const int k = L.adjacency.neighbour[q];
      const float* g = &L.stencil.grad_reverse[3 * q];
      for (int a = 0; a < 3; ++a)
        F[a] -= Hm(k, a, 0) * g[0] + Hm(k, a, 1) * g[1] + Hm(k, a, 2) * g[2];
    }
    const double* s = &L.stencil.grad_sum[3 * p];
    for (int a = 0; a < 3; ++a)
      f[3 * p + a] += F[a] + Hm(p, a, 0) * s[0] + Hm(p, a, 1) * s[1] + Hm(p, a, 2) * s[2];
  }
  return f;
}

struct BaselineScope {
  explicit BaselineScope(bool on) { force_baseline_kernels(on); }
  ~BaselineScope() { force_baseline_kernels(false); }
};

TEST(VectorKernels, StrainPassAndShearGatherAreTheScalarSums) {
  const Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  const std::vector<double> u = random_field(3 * n, 3, 1e-6), H = random_field(6 * n, 4, 1e3);
  const std::vector<double> e_ref = scalar_strains(L, u), f_ref = scalar_multibody(L, H);
  for (bool baseline : {false, true}) {
    BaselineScope scope(baseline);
    std::vector<double> e(6 * n), f(3 * n, 0.0);
    compute_local_strains(L.adjacency, L.stencil, u.data(), e.data(), nullptr, nullptr, n, 2);
    add_multibody_shear_forces(L, H.data(), f.data(), 2);
    EXPECT_EQ(e, e_ref) << (baseline ? "baseline" : "dispatched") << " build";
    EXPECT_EQ(f, f_ref) << (baseline ? "baseline" : "dispatched") << " build";
  }
}

// A whole run through every sweep variant that a case can select: conservative and paper shear,
// the hydro law yielding (its thresholds far inside the random motion) and bond dashpots.
std::vector<double> run(ShearForm form, double bond_viscosity, bool baseline) {
  BaselineScope scope(baseline);
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  LawParameters p;
  p.un_star = p.us_star = 1e-3;
  p.uc1 = 1e-9;
  p.uc2 = 1e-7;
  p.beta_c1 = 0.5;
  p.beta_c2 = 0.2;
  SolverSettings s;
  s.shear_form = form;
  s.threads = 2;
  s.bond_viscosity = bond_viscosity;
  auto groups = make_bond_groups(L, {"hydro"}, {p});
  Solver solver(std::move(L), std::move(groups), {}, s);
  solver.start(test::random_velocities(solver.lattice().particle_count(), 7));
  for (int k = 0; k < 200; ++k)
    solver.step();
  std::vector<double> out = solver.displacement();
  for (const auto& g : solver.groups())
    out.push_back(g->dissipated());
  return out;
}

TEST(VectorKernels, Avx2AndBaselineBuildsGiveTheSameRun) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2: only the baseline build runs here";
  for (ShearForm form : {ShearForm::conservative, ShearForm::paper, ShearForm::none})
    for (double zeta : {0.0, 0.1}) {
      const std::vector<double> avx2 = run(form, zeta, false), base = run(form, zeta, true);
      EXPECT_EQ(avx2, base) << shear_form_name(form) << ", bond_viscosity " << zeta;
      EXPECT_GT(avx2.back(), 0.0) << "the hydro springs did not yield: their paths went untested";
    }
}

} // namespace
} // namespace sb::lattice
