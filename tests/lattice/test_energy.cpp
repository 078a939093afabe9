// Energy (issue 3, "Verification"): an undamped elastic lattice without contact, started from
// random velocities, under the `conservative` shear form keeps its energy; the `paper` form,
// whose stiffness is not symmetric, gains energy. Both at nu = 0.2 and with k_s < 0. With bond
// dashpots (lattice.bond_viscosity) what the motion loses is what they dissipate.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

namespace sb::lattice {
namespace {

struct Drift {
  double growth = 0;      // E(end) / E(0) - 1
  double max_dev = 0;     // max |E(t) / E(0) - 1|
  double max_kinetic = 0; // max kinetic / E(0): <= 1 while the stiffness is positive definite
};

// The solver of an elastic marble-like box (side mm, 1 mm tets, E 40 GPa, 2680 kg/m^3).
std::unique_ptr<Solver> elastic_box(double side, double nu, const SolverSettings& s) {
  Lattice L = test::box_lattice(side, side, side, 1.0, 40e9, nu, 2680);
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  return std::make_unique<Solver>(std::move(L), std::move(groups), RollerConstraints{}, s);
}

Drift run_energy(double nu, ShearForm form, double safety, long steps) {
  SolverSettings s;
  s.shear_form = form;
  s.dt_safety = safety;
  const auto box = elastic_box(6, nu, s);
  Solver& solver = *box;
  const std::size_t n = solver.lattice().particle_count();
  const std::vector<double> v = test::random_velocities(n, 7);
  solver.start(v);
  const double e0 = solver.energy().total();
  Drift d;
  for (long k = 1; k <= steps; ++k) {
    solver.step();
    if (k % 500 == 0 || k == steps) {
      const EnergyBalance e = solver.energy();
      const double rel = e.total() / e0 - 1;
      d.max_kinetic = std::max(d.max_kinetic, e.kinetic / e0);
      d.max_dev = std::max(d.max_dev, std::abs(rel));
      d.growth = rel;
    }
  }
  std::printf("[energy %s nu=%.2f safety=%.2f] %zu particles, %ld steps, dt %.3g s: growth %+.3e, "
              "max |dev| %.3e, max kinetic/E0 %.3f\n",
              shear_form_name(form), nu, safety, n, steps, solver.dt(), d.growth, d.max_dev,
              d.max_kinetic);
  return d;
}

// Issue: within 0.1 % over 10^4 steps. For a linear conservative system the leapfrog energy
// (kinetic as 1/2 m v_{n-1/2}.v_{n+1/2}) is an exact invariant, so what is left is round-off.
// Conserved energy alone does not mean bounded motion (an indefinite stiffness conserves it
// too, with growing kinetic and negative spring energy): the runs with k_s < 0 (nu = 0.31,
// 0.33) must also keep the kinetic energy below the total (positive spring energy).
TEST(Energy, ConservativeShearConservesEnergyAndStaysBounded) {
  for (double nu : {0.2, 0.31, 0.33}) {
    const Drift d = run_energy(nu, ShearForm::conservative, 0.5, 10000);
    EXPECT_LT(d.max_dev, 1e-3) << "nu = " << nu;
    EXPECT_LT(d.max_kinetic, 1.0 + 1e-3) << "nu = " << nu;
  }
}

// The paper form gains energy (issue: +60 % over 10^4 steps at nu = 0.2 at a third of the
// stable dt). Asserted: it grows by far more than the conservative form's bound above.
TEST(Energy, PaperShearGainsEnergy) {
  const Drift d = run_energy(0.2, ShearForm::paper, 1.0 / 3.0, 10000);
  EXPECT_GT(d.growth, 0.01);
}

// Bond dashpots (lattice.bond_viscosity) act on relative motion only: a rigid translation keeps
// its velocity exactly and dissipates nothing (Galilean invariance of c (v_j - v_i) . n).
TEST(Energy, BondDashpotsLeaveARigidTranslationAlone) {
  SolverSettings s;
  s.bond_viscosity = 0.3;
  const auto box = elastic_box(4, 0.2, s);
  Solver& solver = *box;
  const std::size_t n = solver.lattice().particle_count();
  std::vector<double> v(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    v[3 * p] = 10.0, v[3 * p + 1] = -3.0, v[3 * p + 2] = 1.0;
  solver.start(v);
  for (int k = 0; k < 200; ++k)
    solver.step();
  // u = v t to round-off: the relative normal velocities are differences of equal numbers (0).
  for (std::size_t p = 0; p < n; ++p)
    EXPECT_EQ(solver.velocity()[3 * p], 10.0);
  EXPECT_EQ(solver.energy().damping, 0.0);
}

// Random motion of the elastic box with dashpots: the motion dies out and what it loses is what
// the dashpots dissipate, at zeta = 0.2 and at the largest the key accepts, 1. The leapfrog work of
// each dashpot force (its force times the central displacement) is counted, which the scheme's
// energy balances to round-off when dt is constant: within 1e-3 of E0 while more than half of E0 is
// dissipated (the printed line gives the figures).
TEST(Energy, BondDashpotsDissipateWhatTheMotionLoses) {
  // (zeta, dt_safety): the last at the largest safety the key accepts, where only the damped
  // bound (stable_time_step.hpp) keeps the step stable.
  for (const auto [zeta, safety] :
       {std::pair{0.2, 0.5}, std::pair{1.0, 0.5}, std::pair{1.0, 1.0}}) {
    SolverSettings s;
    s.bond_viscosity = zeta;
    s.dt_safety = safety;
    const auto box = elastic_box(6, 0.2, s);
    Solver& solver = *box;
    const std::size_t n = solver.lattice().particle_count();
    solver.start(test::random_velocities(n, 7));
    const double e0 = solver.energy().total();
    for (int k = 0; k < 2000; ++k)
      solver.step();
    const EnergyBalance e = solver.energy();
    std::printf("[dashpots zeta=%.1f, safety %.1f] %zu particles, 2000 steps, dt %.3g s: kinetic "
                "+ spring %.4f E0, dashpots %.4f E0, total %.6f E0\n",
                zeta, safety, n, solver.dt(), (e.kinetic + e.spring) / e0, e.damping / e0,
                e.total() / e0);
    // Booked as numerical damping, as the continuum books its artificial viscosity.
    EXPECT_GT(e.damping, 0.5 * e0) << zeta;
    EXPECT_EQ(e.dissipated, 0.0) << zeta;
    EXPECT_NEAR(e.total() / e0, 1.0, 1e-3) << zeta;
  }
}

} // namespace
} // namespace sb::lattice
