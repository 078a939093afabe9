// The fused pass for linear normal springs (every law linear, shear form none: one sweep over
// the bonds adds each force to both ends) against the general path (per-bond law sweep, then the
// per-particle gather), on the same lattice from the same random velocities. The brittle law
// with infinite strengths is the same spring but not declared linear, so it takes the general
// path: the two runs differ only in the order of the floating-point sums.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sb::lattice {
namespace {

struct Result {
  bool fused = false;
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
  Result r{solver.fused_linear_springs(), solver.displacement(), {}};
  for (std::size_t b = 0; b < solver.lattice().bond_count(); ++b)
    r.fn.push_back(solver.bond_forces().fn(b));
  return r;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, std::abs(a[k] - b[k]));
    m = std::max(m, std::abs(b[k]));
  }
  return d / m;
}

// 500 steps of a stable linear system: round-off differences of the summation order (~1e-16
// per step) do not grow exponentially, so 1e-12 of the largest value is a wide margin.
TEST(FusedSprings, LinearNormalSpringsMatchTheSweepAndGatherPath) {
  const Result fused = run("elastic", 1, 500);
  const Result general = run("brittle", 1, 500);
  const Result fused2 = run("elastic", 2, 500);
  ASSERT_TRUE(fused.fused);
  ASSERT_FALSE(general.fused);
  const double du = max_rel_diff(fused.u, general.u), df = max_rel_diff(fused.fn, general.fn);
  const double dt = max_rel_diff(fused2.u, fused.u);
  std::printf("fused vs sweep+gather after 500 steps: displacement %.2e, bond forces %.2e; 2 vs 1 "
              "threads %.2e\n",
              du, df, dt);
  EXPECT_LT(du, 1e-12);
  EXPECT_LT(df, 1e-12);
  EXPECT_LT(dt, 1e-12);
}

} // namespace
} // namespace sb::lattice
