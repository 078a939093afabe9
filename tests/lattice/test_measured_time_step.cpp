// lattice.time_step = "measured" (lattice_frequency.hpp, workbench/base/lanczos.hpp): the Lanczos
// omega_max against closed forms and the assembled stiffness, the contact's diagonal bound by hand,
// and the step it gives against the explicit scheme's actual stability limit.
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/lattice_frequency.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"
#include "workbench/base/lanczos.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sb::lattice {
namespace {

// The (2, -1) tridiagonal Toeplitz matrix of size m has eigenvalues 2 - 2 cos(k pi / (m + 1)).
TEST(MeasuredTimeStep, TridiagonalTopEigenvalueIsTheClosedForm) {
  for (std::size_t m : {1u, 2u, 7u, 40u}) {
    const std::vector<double> a(m, 2.0), b(m - 1, -1.0);
    const double exact = 2.0 + 2.0 * std::cos(M_PI / double(m + 1));
    // Bisection stops at a relative width of 1e-15, returning the interval's top.
    EXPECT_NEAR(tridiagonal_lambda_max(a, b), exact, 4e-15 * exact) << m;
  }
}

TEST(MeasuredTimeStep, LanczosFindsTheHighestFrequencyOfTheAssembledStiffness) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  for (ShearForm form : {ShearForm::conservative, ShearForm::none}) {
    const double exact = test::dense_omega_max(L, form);
    const double w30 = measured_omega_max(L, form, {1.0}, 1);
    const double w120 = measured_omega_max(L, form, {1.0}, 1, 120);
    const double bound =
        time_step_bound(bonded_stiffness_bound(L, form, {1.0}), L.particles.mass).omega_max;
    std::printf("[measured omega %s] exact %.8g rad/s, 30 steps %+.2e, 120 steps %+.2e, "
                "Gershgorin x%.3f\n",
                shear_form_name(form), exact, w30 / exact - 1, w120 / exact - 1, bound / exact);
    // A Rayleigh quotient over a Krylov space: never above the top eigenvalue (round-off aside).
    EXPECT_LE(w30, exact * (1 + 1e-12));
    EXPECT_LE(w120, exact * (1 + 1e-12));
    // 30 steps, the default: within 1 % (measured -1.1e-3 on this cube, -4.5e-4 at worst on
    // the headline's three lattices, bench/lattice_time_step), which the safety factor covers;
    // 120 steps converge.
    EXPECT_GT(w30, exact * (1 - 1e-2));
    EXPECT_NEAR(w120, exact, 1e-8 * exact);
  }
  // The laws' largest tangent: every k_n times 2 is what the measurement must see.
  Lattice stiff = L;
  for (auto& k : stiff.bonds.kn)
    k *= 2.0;
  const double exact = test::dense_omega_max(stiff, ShearForm::conservative);
  EXPECT_NEAR(measured_omega_max(L, ShearForm::conservative, {2.0}, 1, 120), exact, 1e-8 * exact);
  EXPECT_THROW(measured_omega_max(L, ShearForm::paper, {1.0}, 1), std::logic_error);
  // Per body: two blocks, the second's k_n x 3; the lattice's own k_n come back bit for bit.
  Lattice blocks = test::colliding_blocks(0.5, 0.0).lattice;
  const auto kn = blocks.bonds.kn;
  Lattice stiff_b = blocks;
  for (std::size_t b = 0; b < stiff_b.bond_count(); ++b)
    if (stiff_b.bonds.body[b] == 1) stiff_b.bonds.kn[b] *= 3.0;
  const double exact_b = test::dense_omega_max(stiff_b, ShearForm::conservative);
  EXPECT_NEAR(measured_omega_max(blocks, ShearForm::conservative, {1.0, 3.0}, 1, 120), exact_b,
              1e-8 * exact_b);
  EXPECT_EQ(blocks.bonds.kn, kn);
}

// omega^2 = omega_bonded^2 + max_r extra_r / m_p over the particles with contact rows.
TEST(MeasuredTimeStep, ContactRowsAddTheirLargestRatioToOmegaSquared) {
  const std::vector<double> mass = {2.0, 4.0, 1.0}, extra = {8.0, 12.0, 4.0};
  const std::vector<int> index = {-1, 0, -1}; // particle 1 holds rows 8, 12, 4 N/m
  const TimeStepBound b = measured_time_step_bound(3.0, extra, index, mass);
  EXPECT_DOUBLE_EQ(b.omega_max, std::sqrt(9.0 + 12.0 / 4.0));
  EXPECT_DOUBLE_EQ(b.dt_critical, 2.0 / std::sqrt(12.0));
  EXPECT_EQ(b.critical_particle, 1);
  const TimeStepBound none = measured_time_step_bound(3.0, {}, {}, mass);
  EXPECT_DOUBLE_EQ(none.omega_max, 3.0);
  EXPECT_EQ(none.critical_particle, -1);
}

// The explicit scheme is stable for omega_max dt < 2: an elastic lattice from random velocities
// keeps its energy at dt = 0.95 x 2 / omega_measured, so the estimate is within 5 % below the true
// omega_max (what the test checks of its accuracy), and blows up at 1.05 x, so the step is wired
// to the measured omega and not to a smaller one (the Gershgorin bound's step is 1/1.66 of it).
double energy_growth(double safety) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::vector<double> v = test::random_velocities(L.particle_count(), 3);
  SolverSettings s;
  s.time_step = TimeStepMode::measured;
  s.dt_safety = safety;
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  solver.start(v);
  const double e0 = solver.energy().total();
  try {
    for (int k = 0; k < 400; ++k)
      solver.step();
  } catch (const std::exception&) { // an instability the solver stopped on
    return INFINITY;
  }
  const double e = solver.energy().total();
  return std::isfinite(e) ? e / e0 : INFINITY;
}

TEST(MeasuredTimeStep, TheStepIsTheSchemesStabilityLimit) {
  const double stable = energy_growth(0.95), unstable = energy_growth(1.05);
  std::printf("[measured step] energy after 400 steps / start: %.12f at 0.95, %.3g at 1.05\n",
              stable, unstable);
  // Leapfrog keeps 1/2 m v_{n-1/2}.v_{n+1/2} + W of a linear system exactly (round-off only).
  EXPECT_NEAR(stable, 1.0, 1e-9);
  // Beyond the limit the top mode grows by about 1.9 per step (omega dt = 2.1). It flips sign
  // every step, so its m v_{n-1/2}.v_{n+1/2} is negative and the sum with W may have either sign:
  // the growth is in the magnitude.
  EXPECT_GT(std::abs(unstable), 1e6);
}

// Two blocks that collide: the contact's rows lower the measured step as they do the bound's,
// and the run keeps its energy and momentum.
TEST(MeasuredTimeStep, ContactLowersTheMeasuredStep) {
  const double gap_mm = 0.5, v0 = 50.0;
  const auto run = [&](TimeStepMode mode, double safety, double* dt0, double* dt1) {
    auto [L, v] = test::colliding_blocks(gap_mm, v0);
    SolverSettings s;
    s.time_step = mode;
    s.dt_safety = safety;
    auto groups = make_bond_groups(L, {"elastic", "elastic"}, {LawParameters{}, LawParameters{}});
    Solver solver(std::move(L), std::move(groups), {}, s);
    solver.start(v);
    const double e0 = solver.energy().total();
    *dt0 = solver.dt();
    double max_dev = 0;
    while (solver.time() < gap_mm * 1e-3 / v0 + 3 * 4e-3 / 4000) {
      solver.step();
      if (solver.steps() % 10 == 0)
        max_dev = std::max(max_dev, std::abs(solver.energy().total() / e0 - 1));
    }
    *dt1 = solver.dt();
    return max_dev;
  };
  double b0, b1, m0, m1;
  const double dev_bound = run(TimeStepMode::bound, 0.5, &b0, &b1);
  const double dev_measured = run(TimeStepMode::measured, 0.9, &m0, &m1);
  std::printf("[measured step, contact] dt before / after contact: bound %.4g / %.4g ns, "
              "measured %.4g / %.4g ns; energy max dev %.2e / %.2e\n",
              b0 * 1e9, b1 * 1e9, m0 * 1e9, m1 * 1e9, dev_bound, dev_measured);
  EXPECT_LT(m1, m0);       // the contact rows lowered it
  EXPECT_GT(m0, 2.5 * b0); // 0.9 / 0.5 x the Gershgorin bound's slack (1.5-1.8 measured)
  EXPECT_GT(m1, b1);
  // The contact test's own energy tolerance (test_contact.cpp: penalty contact, 1 %).
  EXPECT_LT(dev_bound, 0.01);
  EXPECT_LT(dev_measured, 0.01);
}

} // namespace
} // namespace sb::lattice
