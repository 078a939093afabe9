// Flyer/specimen contact (surface_contact.hpp): two elastic blocks, one thrown at the other
// across a gap. Momentum is conserved exactly (every contact force has its reaction), contact
// starts when the geometric gap has closed (gap / v), and energy is conserved to the accuracy
// of the penalty contact.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::lattice {
namespace {

TEST(Contact, BlocksCollideConservingMomentumAndStartAtGapClosure) {
  const double gap_mm = 0.5, v0 = 50.0;
  auto [L, v] = test::colliding_blocks(gap_mm, v0);
  const std::size_t n = L.particle_count();
  std::vector<double> mass = L.particles.mass;
  SolverSettings s;
  auto groups = make_bond_groups(L, {"elastic", "elastic"}, {LawParameters{}, LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  solver.start(v);
  const double e0 = solver.energy().total();
  const auto momentum = [&] {
    double pz = 0;
    for (std::size_t p = 0; p < n; ++p)
      pz += mass[p] * solver.velocity()[3 * p + 2];
    return pz;
  };
  const double p0 = momentum();
  const double t_end = gap_mm * 1e-3 / v0 + 3 * 4e-3 / 4000; // gap, then a few wave transits
  double max_dev = 0;
  while (solver.time() < t_end) {
    solver.step();
    if (solver.steps() % 20 == 0)
      max_dev = std::max(max_dev, std::abs(solver.energy().total() / e0 - 1));
  }
  const double t_contact = solver.first_contact_time();
  std::printf("[contact] first contact %.4g us (gap/v %.4g us), momentum drift %.2e, energy "
              "max dev %.3e, dt %.3g ns (initial %.3g)\n",
              t_contact * 1e6, gap_mm * 1e-3 / v0 * 1e6, momentum() / p0 - 1, max_dev,
              solver.dt() * 1e9, solver.dt_initial() * 1e9);
  // Contact starts within one step of gap / v (the faces are flat and parallel).
  EXPECT_NEAR(t_contact, gap_mm * 1e-3 / v0, 2 * solver.dt_initial());
  // Momentum: every contact force has its reaction; the velocity kick is linear in the forces.
  EXPECT_NEAR(momentum() / p0, 1.0, 1e-10);
  EXPECT_LT(max_dev, 0.01);
}

} // namespace
} // namespace sb::lattice
