// The fused pass for linear normal springs (every law linear, shear form none: one sweep over
// the bonds adds each force to both ends) against the general path (the per-bond law sweep with
// its per-bond results and law bookkeeping, bond_group.hpp), on the same lattice from the same
// random velocities. The brittle law with infinite strengths is the same spring but not declared
// linear, so it takes the general path: the two runs differ only in the order of the floating-point
// sums. On one thread (and no contact, rollers or damping) the fused case runs in the
// LinearSpringNetwork, on two in the 3n fused pass: all three are compared, and the network's
// forces alone for several block sizes.
#include "lattice/lattice_solver.hpp"
#include "lattice/linear_spring_network.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sb::lattice {
namespace {

struct Result {
  bool fused = false, network = false;
  std::vector<double> u, fn;
};

Result run(const std::string& law, int threads, long steps) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  SolverSettings s;
  s.shear_form = ShearForm::none;
  s.threads = threads;
  auto groups = make_bond_groups(L, {law}, {LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  const std::vector<double> v = test::random_velocities(n, 11);
  solver.start(v);
  for (long k = 0; k < steps; ++k)
    solver.step();
  Result r{solver.fused_linear_springs(), solver.spring_network(), solver.displacement(), {}};
  for (std::size_t b = 0; b < solver.lattice().bond_count(); ++b)
    r.fn.push_back(solver.bond_forces().fn(b));
  return r;
}

// 500 steps of a stable linear system: round-off differences of the summation order (~1e-16
// per step) do not grow exponentially, so 1e-12 of the largest value is a wide margin.
TEST(FusedSprings, LinearNormalSpringsMatchTheGeneralLawSweep) {
  const Result fused = run("elastic", 1, 500);
  const Result general = run("brittle", 1, 500);
  const Result fused2 = run("elastic", 2, 500);
  ASSERT_TRUE(fused.fused);
  ASSERT_TRUE(fused.network);
  ASSERT_FALSE(fused2.network);
  ASSERT_FALSE(general.fused);
  const double du = test::max_rel_diff(fused.u, general.u),
               df = test::max_rel_diff(fused.fn, general.fn);
  const double dt = test::max_rel_diff(fused2.u, fused.u);
  std::printf("fused (network, 1 thread) vs the law sweep after 500 steps: displacement %.2e, bond "
              "forces %.2e; 3n pass (2 threads) vs network %.2e\n",
              du, df, dt);
  EXPECT_LT(du, 1e-12);
  EXPECT_LT(df, 1e-12);
  EXPECT_LT(dt, 1e-12);
}

// The network against the 3n fused pass, for blocks of 1 (every row alone), 7 (blocks end
// inside runs of equal row lengths) and 4096 (one block): the forces at a random displacement
// field (sums in another order: 1e-13 of the largest force is ~500 ulps), and 200 steps from
// random velocities with the 3n pass and its own kick-drift loop (the kick-drift inside the
// network's sweep must reach every particle before a row reads it: a row run early reads an
// old u and the runs part at O(dt a) within a step, far above the 1e-12 asserted).
TEST(FusedSprings, SpringNetworkMatchesTheFusedPassForAnyBlockSize) {
  const Lattice L = test::box_lattice(9, 8, 7, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  const std::vector<double> u = test::random_velocities(n, 5); // used as displacements
  const std::vector<double> v0 = test::random_velocities(n, 6), zero(3 * n, 0.0);
  std::vector<double> f3(3 * n), scratch;
  linear_normal_spring_forces(L, u.data(), f3.data(), scratch, 1);
  // 200 steps of the 3n path, dt a tenth of the largest stable step (well inside the bound).
  const double dt = 1e-8;
  std::vector<double> u3(3 * n, 0.0), v3 = v0, a3(3 * n, 0.0);
  for (int k = 0; k < 200; ++k) {
    for (std::size_t p = 0; p < n; ++p)
      for (int a = 0; a < 3; ++a) {
        v3[3 * p + a] += dt * a3[3 * p + a] / L.particles.mass[p];
        u3[3 * p + a] += dt * v3[3 * p + a];
      }
    linear_normal_spring_forces(L, u3.data(), a3.data(), scratch, 1);
  }
  for (int block : {1, 7, 4096}) {
    LinearSpringNetwork net(L, block);
    net.load(u.data(), zero.data(), zero.data());
    net.compute_forces();
    std::vector<double> u2(3 * n), v2(3 * n), f(3 * n);
    net.store(u2.data(), v2.data(), f.data());
    EXPECT_EQ(u2, u) << "block " << block;
    const double df = test::max_rel_diff(f, f3);
    EXPECT_LT(df, 1e-13) << "block " << block;
    net.load(zero.data(), v0.data(), zero.data());
    for (int k = 0; k < 200; ++k)
      net.step(dt, dt);
    net.store(u2.data(), v2.data(), f.data());
    const double du = test::max_rel_diff(u2, u3);
    std::printf("network, block %d: forces %.2e, 200 steps: displacement %.2e vs the 3n pass\n",
                block, df, du);
    EXPECT_LT(du, 1e-12) << "block " << block;
    // The baseline kernel (SSE2 pairs) gives the same bits as the AVX2 one.
    LinearSpringNetwork base(L, block, false);
    base.load(zero.data(), v0.data(), zero.data());
    for (int k = 0; k < 200; ++k)
      base.step(dt, dt);
    std::vector<double> u4(3 * n), v4(3 * n), f4(3 * n);
    base.store(u4.data(), v4.data(), f4.data());
    EXPECT_EQ(u4, u2) << "block " << block << (net.avx2() ? "" : " (this CPU has no AVX2)");
    EXPECT_EQ(f4, f) << "block " << block;
  }
}

} // namespace
} // namespace sb::lattice
