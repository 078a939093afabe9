// The lattice's half of a bridging-domain overlap (lattice/energy_weights.hpp), on the 6 mm box
// lattice with the conservative multi-body shear.
#include "lattice/energy_weights.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sb::lattice {
namespace {

Solver box_solver(Lattice L) {
  SolverSettings s;
  s.shear_form = ShearForm::conservative;
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  return Solver(std::move(L), std::move(groups), {}, s);
}

// A weight falling linearly from 1 to 0.2 along z. The kernels take k_n and k_s per bond, and the
// stored energy reads the same arrays, so the weighted lattice is again a conservative system of
// the same kind; what this checks is that the weighted springs and masses make a stable one (no
// particle left with a vanishing mass against its springs) that keeps the leapfrog's energy, an
// exact invariant of a linear conservative system, to round-off: 1e-6 over 3000 steps.
TEST(EnergyWeights, AWeightedLatticeKeepsItsEnergy) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  apply_energy_weights(L, [](const Vec3& x) { return 1.0 - 0.8 * x[2] / 6e-3; });
  const std::size_t n = L.particle_count();
  Solver solver = box_solver(std::move(L));
  solver.start(test::random_velocities(n, 11));
  const double e0 = solver.energy().total();
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    solver.step();
    if (k % 100 == 99) worst = std::max(worst, std::abs(solver.energy().total() / e0 - 1));
  }
  EXPECT_LT(worst, 1e-6);
}

// A uniform weight c scales every spring and every mass by c: the accelerations, the time step
// and so the motion are those of the unweighted lattice, and every energy is c times its own.
// c is a power of two so that the single-precision stiffnesses (lattice.hpp's BondScalar) scale
// exactly: any other c rounds each k to float again (~6e-8), and the motions would differ by that.
TEST(EnergyWeights, AUniformWeightScalesTheEnergyAndKeepsTheMotion) {
  const double c = 0.25;
  Lattice weighted = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  Lattice plain = weighted;
  apply_energy_weights(weighted, [&](const Vec3&) { return c; });
  const std::size_t n = plain.particle_count();
  Solver a = box_solver(std::move(weighted)), b = box_solver(std::move(plain));
  EXPECT_NEAR(a.dt() / b.dt(), 1.0, 1e-12);
  const auto v = test::random_velocities(n, 5);
  a.start(v);
  b.start(v);
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
  }
  EXPECT_NEAR(a.energy().total() / (c * b.energy().total()), 1.0, 1e-10);
  EXPECT_NEAR(a.energy().kinetic / (c * b.energy().kinetic), 1.0, 1e-10);
}

TEST(EnergyWeights, RefusesAParticleLeftWithoutWeightedBonds) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  EXPECT_THROW(apply_energy_weights(L, [](const Vec3& x) { return x[2] > 3e-3 ? 0.0 : 1.0; }),
               std::invalid_argument);
  Lattice M = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  EXPECT_THROW(apply_energy_weights(M, [](const Vec3&) { return 1.5; }), std::invalid_argument);
}

} // namespace
} // namespace sb::lattice
