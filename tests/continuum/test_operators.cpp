// The matrix-free internal force against two independent evaluations of the same integral:
// the textbook FEValues cell loop (any law, with history and viscosity) and, for linear
// elasticity, the assembled sparse stiffness times u. Tolerance 1e-12 relative (2-norm): the
// three differ only by floating-point summation order (sum factorisation vs. full shape-function
// tables), which is ~1e-15 per entry.
#include "continuum/reference_operators.hpp"
#include "continuum_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::continuum {
namespace {

using V = DistributedVector;

/// A smooth-ish deterministic field with amplitude `amp` m (strain ~ amp / h).
void fill(V& x, double amp, double phase) {
  for (const auto i : x.locally_owned_elements())
    x(i) = amp * std::sin(0.37 * double(i) + phase) * std::cos(0.011 * double(i));
}

double relative_difference(const V& a, const V& b) {
  V d(a);
  d -= b;
  return d.l2_norm() / b.l2_norm();
}

std::vector<std::string> small_bar(int degree) {
  return testing::narrow_bar(2.0, 1.0, degree);
}

class OperatorAgreement : public ::testing::TestWithParam<int> {};

TEST_P(OperatorAgreement, ElasticMatrixFreeEqualsFEValuesLoopAndAssembledMatrix) {
  const sb::Scene scene = testing::confined_bar(small_bar(GetParam()));
  auto solver = testing::set_up(scene);
  V u, v, f_mf, f_fe;
  for (V* x : {&u, &v, &f_mf, &f_fe})
    solver->initialize_vector(*x);
  fill(u, 1e-6, 0.1);
  v = 0;
  ForceOptions opt;
  solver->internal_force(u, v, f_mf, opt);
  fevalues_internal_force(solver->mapping(), solver->dof_handler(), solver->model(), u, v, f_fe,
                          opt);
  AssembledStiffness K;
  K.assemble(solver->mapping(), solver->dof_handler(), solver->model());
  dealii::Vector<double> us, fs;
  copy_to_serial(u, us);
  fs.reinit(us.size());
  K.vmult(fs, us);
  V f_k(f_mf);
  copy_from_serial(fs, f_k);

  EXPECT_GT(f_fe.l2_norm(), 0.0);
  EXPECT_LT(relative_difference(f_mf, f_fe), 1e-12);
  EXPECT_LT(relative_difference(f_mf, f_k), 1e-12);
  std::printf("degree %d: |MF - FEValues| / |FEValues| = %.2e, |MF - K u| / |K u| = %.2e\n",
              GetParam(), relative_difference(f_mf, f_fe), relative_difference(f_mf, f_k));
}

TEST_P(OperatorAgreement, EveryLawWithHistoryAndViscosityMatchesFEValuesLoop) {
  auto overrides = small_bar(GetParam());
  overrides.push_back("bodies.flyer.continuum_law=\"eos_j2\"");
  overrides.push_back("bodies.marble1.continuum_law=\"rock\"");
  overrides.push_back("bodies.marble2.continuum_law=\"rock\"");
  overrides.push_back("continuum.viscosity=true");
  const sb::Scene scene = testing::confined_bar(overrides);
  auto solver = testing::set_up(scene);
  V u, v, f_mf, f_fe;
  for (V* x : {&u, &v, &f_mf, &f_fe})
    solver->initialize_vector(*x);
  // Two committed steps with large strains (up to ~1e-1) leave plastic strain, EOS energy and
  // damage that differ from point to point; then compare a trial evaluation (not committed).
  const double amp = 2e-5 / GetParam();
  ForceOptions commit;
  commit.commit = true;
  commit.dt = 1e-8;
  for (int k = 0; k < 2; ++k) {
    fill(u, amp * (k + 1), 0.2 * k);
    fill(v, 50.0, 0.5 + k);
    commit.time = k * commit.dt;
    solver->internal_force(u, v, f_mf, commit);
  }
  double damage = 0;
  for (double d : solver->model().recorded_damage())
    damage = std::max(damage, d);
  ForceOptions trial;
  trial.time = 2 * commit.dt;
  trial.dt = commit.dt;
  trial.record_stress = true;
  fill(u, 1.5 * amp, 1.3);
  fill(v, 80.0, 2.1);
  solver->internal_force(u, v, f_mf, trial);
  for (double d : solver->model().recorded_damage())
    damage = std::max(damage, d);
  fevalues_internal_force(solver->mapping(), solver->dof_handler(), solver->model(), u, v, f_fe,
                          trial);
  EXPECT_GT(damage, 0.1) << "the rock law should have damaged somewhere (history is exercised)";
  EXPECT_LT(relative_difference(f_mf, f_fe), 1e-12);
  std::printf("degree %d, eos_j2 + rock + viscosity: |MF - FEValues| / |FEValues| = %.2e\n",
              GetParam(), relative_difference(f_mf, f_fe));
}

INSTANTIATE_TEST_SUITE_P(Degrees, OperatorAgreement, ::testing::Values(1, 2));

} // namespace
} // namespace sb::continuum
