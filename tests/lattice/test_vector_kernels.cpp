// The 4-wide kernels (lattice/vec4.hpp: the strain pass, the multi-body shear gather and the bond
// sweep) against plain scalar sums written here from the formulas (in the kernels' summation
// order), and their AVX2 build against their baseline build. Every lane computes the scalar
// expression in the scalar order and neither build contracts to FMA, so all of them must agree bit
// for bit: the tolerance is zero.
#include "lattice/bond_group.hpp"
#include "lattice/bonded_forces.hpp"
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

// One conservative sweep of elastic springs (one thread: every bond in storage order, a row's
// F_i and H_i summed apart and added at the row's end) against the formulas of
// bond_kinematics.hpp and bond_group.hpp written out in scalars.
TEST(VectorKernels, BondSweepIsTheScalarFormulas) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count(), nb = L.bond_count();
  const std::vector<double> u = random_field(3 * n, 5, 1e-6);
  const std::vector<double> e = scalar_strains(L, u);
  std::vector<double> F_ref(3 * n, 0.0), H_ref(6 * n, 0.0), f_ref(4 * nb);
  const Bonds& B = L.bonds;
  for (std::size_t b = 0; b < nb;) {
    const int i = B.i[b];
    double Fi[3] = {0, 0, 0}, Hi[6] = {0, 0, 0, 0, 0, 0};
    for (; b < nb && B.i[b] == i; ++b) {
      const int j = B.j[b];
      const auto n3 = B.normal(b);
      const double l = B.length(b);
      const double* ei = &e[6 * i];
      const double* ej = &e[6 * j];
      const double xx = 0.5 * (ei[0] + ej[0]), yy = 0.5 * (ei[1] + ej[1]),
                   zz = 0.5 * (ei[2] + ej[2]), yz = 0.5 * (ei[3] + ej[3]),
                   xz = 0.5 * (ei[4] + ej[4]), xy = 0.5 * (ei[5] + ej[5]);
      const double t[3] = {xx * n3[0] + xy * n3[1] + xz * n3[2],
                           xy * n3[0] + yy * n3[1] + yz * n3[2],
                           xz * n3[0] + yz * n3[1] + zz * n3[2]};
      const double tn = t[0] * n3[0] + t[1] * n3[1] + t[2] * n3[2];
      double fs[3], Fb[3];
      const double delta = (u[3 * j] - u[3 * i]) * n3[0] + (u[3 * j + 1] - u[3 * i + 1]) * n3[1] +
                           (u[3 * j + 2] - u[3 * i + 2]) * n3[2];
      const double fn = B.kn[b] * delta;
      for (int a = 0; a < 3; ++a) {
        fs[a] = (1.0 * B.ks[b]) * (l * (t[a] - tn * n3[a]));
        Fb[a] = fn * n3[a];
      }
      const double h = 0.5 * l;
      const double T[6] = {h * fs[0] * n3[0],
                           h * fs[1] * n3[1],
                           h * fs[2] * n3[2],
                           0.5 * h * (fs[1] * n3[2] + fs[2] * n3[1]),
                           0.5 * h * (fs[0] * n3[2] + fs[2] * n3[0]),
                           0.5 * h * (fs[0] * n3[1] + fs[1] * n3[0])};
      for (int c = 0; c < 6; ++c) {
        Hi[c] += T[c];
        H_ref[6 * j + c] += T[c];
      }
      for (int a = 0; a < 3; ++a) {
        Fi[a] += Fb[a];
        F_ref[3 * j + a] -= Fb[a];
      }
      f_ref[4 * b] = fn;
      for (int a = 0; a < 3; ++a)
        f_ref[4 * b + 1 + a] = fs[a];
    }
    for (int a = 0; a < 3; ++a)
      F_ref[3 * i + a] += Fi[a];
    for (int c = 0; c < 6; ++c)
      H_ref[6 * i + c] += Hi[c];
  }
  for (bool baseline : {false, true}) {
    BaselineScope scope(baseline);
    auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
    std::vector<BondGroup*> group_ptrs;
    for (const auto& g : groups)
      group_ptrs.push_back(g.get());
    BondedWork work(L, ShearForm::conservative);
    BondSweepInput in;
    in.bonds = &L.bonds;
    in.u = u.data();
    std::vector<double> F(3 * n);
    sweep_bonds(L, ShearForm::conservative, group_ptrs, in, work, F.data());
    const char* build = baseline ? "baseline" : "dispatched";
    EXPECT_EQ(work.strain, e) << build;
    EXPECT_EQ(F, F_ref) << build;
    EXPECT_EQ(work.hstress, H_ref) << build;
    EXPECT_EQ(work.forces.packed, f_ref) << build;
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
  // (On a CPU without AVX2 both runs take the baseline build: then this checks that a run repeats
  // bit for bit, and that the hydro springs yield.)
  for (ShearForm form : {ShearForm::conservative, ShearForm::paper, ShearForm::none})
    for (double zeta : {0.0, 0.1}) {
      const std::vector<double> avx2 = run(form, zeta, false), base = run(form, zeta, true);
      EXPECT_EQ(avx2, base) << shear_form_name(form) << ", bond_viscosity " << zeta;
      EXPECT_GT(avx2.back(), 0.0) << "the hydro springs did not yield: their paths went untested";
    }
}

} // namespace
} // namespace sb::lattice
