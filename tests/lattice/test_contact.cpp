// Flyer/specimen contact (surface_contact.hpp): two elastic blocks, one thrown at the other
// across a gap. Momentum is conserved exactly (every contact force has its reaction), contact
// starts when the geometric gap has closed (gap / v), and energy is conserved to the accuracy
// of the penalty contact; the contact force the model reports on a body is what changes that
// body's momentum.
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

// SurfaceContact::force_on, the impact face's force (lattice_model.hpp): over a collision,
// the sum of each step's reported force on block a times the kick that applies it (1/2 of the
// steps before and after, the leapfrog with a changing step) is block a's momentum change, read
// from the velocities the integrator produced. Both of a's roles count: its particles as slaves
// and its faces as masters (their reactions).
TEST(Contact, TheReportedForceOnABodyIsTheRateOfChangeOfItsMomentum) {
  const double gap_mm = 0.5, v0 = 50.0;
  auto [L, v] = test::colliding_blocks(gap_mm, v0);
  const std::size_t n = L.particle_count();
  const std::vector<double> mass = L.particles.mass;
  const std::vector<int> component = L.particles.component;
  const int a = component[0]; // particle 0 is in block a (body "a", colliding_blocks)
  ASSERT_EQ(L.body_names[static_cast<std::size_t>(L.particles.body[0])], "a");
  auto groups = make_bond_groups(L, {"elastic", "elastic"}, {LawParameters{}, LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, SolverSettings{});
  solver.start(v);
  const auto momentum_of_a = [&] {
    double pz = 0;
    for (std::size_t p = 0; p < n; ++p)
      if (component[p] == a) pz += mass[p] * solver.velocity()[3 * p + 2];
    return pz;
  };
  solver.step();
  const double p1 = momentum_of_a(), p_a0 = p1; // v_{1/2}: before any contact (the gap is open)
  double impulse = 0, peak = 0;
  const double t_end = gap_mm * 1e-3 / v0 + 3 * 4e-3 / 4000;
  while (solver.time() < t_end) {
    const double dt_taken = solver.dt();
    solver.step();
    // F_n (this step's forces) enters the next kick, 1/2 (dt_n-1 + dt_n).
    const double force = solver.contact().force_on(a, 2);
    impulse += 0.5 * (dt_taken + solver.dt()) * force;
    peak = std::max(peak, std::abs(force));
  }
  solver.step(); // applies the last force
  const double change = momentum_of_a() - p1;
  std::printf("[contact] block a: momentum change %.6e N s, reported impulse %.6e N s, peak "
              "force %.4g N\n",
              change, impulse, peak);
  ASSERT_GT(peak, 0.0);
  // The collision takes a large share of a's momentum (a and b alike: up to all of it)...
  EXPECT_LT(change, -0.2 * p_a0);
  // ...and the reported forces account for it to rounding (a sum of ~1000 terms).
  EXPECT_NEAR(impulse / change, 1.0, 1e-9);
}

} // namespace
} // namespace sb::lattice
