// The continuum's side of a coupled run (explicit_solver.hpp): cell energy weights and a step
// that follows the lattice's, on the narrow confined bar.
#include "continuum_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sb::continuum {
namespace {

std::unique_ptr<Solver> bar_solver(const sb::Scene& scene, double weight) {
  ensure_mpi();
  SolverOptions options;
  options.comm = MPI_COMM_SELF;
  auto solver = make_solver(scene, options);
  if (weight < 1) solver->set_energy_weight([weight](const dealii::Point<3>&) { return weight; });
  solver->setup(testing::hex_mesh(scene));
  return solver;
}

// A uniform weight c scales every cell's stress and every lumped mass by c: the accelerations,
// the time step and so the motion are the unweighted bar's, the gauges (the law's own stress)
// read the same, and every energy is c times its own. Agreement to 1e-9: the two runs differ
// only by the rounding of c x (the same numbers).
TEST(CouplingSide, AUniformCellWeightKeepsTheMotionAndScalesTheEnergy) {
  const sb::Scene scene = testing::confined_bar(testing::narrow_bar(0.5, 0.25));
  const double c = 0.3;
  auto weighted = bar_solver(scene, c), plain = bar_solver(scene, 1.0);
  EXPECT_NEAR(weighted->dt() / plain->dt(), 1.0, 1e-12);
  const sb::StepOutputs all{true, false, true};
  weighted->start(all);
  plain->start(all);
  for (int n = 0; n < 400; ++n) { // past the impact (~0.5 mm gap at 385 m/s: 1.3 us)
    weighted->step(all);
    plain->step(all);
  }
  std::vector<double> a, b;
  weighted->sample(a);
  plain->sample(b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(std::abs(b[0]), 1e8) << "the wave must have reached gauge 1";
  for (std::size_t g = 0; g < a.size(); ++g)
    EXPECT_NEAR(a[g], b[g], 1e-9 * std::abs(b[g])) << g;
  const sb::EnergyBalance ea = weighted->energy(), eb = plain->energy();
  EXPECT_NEAR(ea.kinetic / (c * eb.kinetic), 1.0, 1e-9);
  EXPECT_NEAR(ea.stored / (c * eb.stored), 1.0, 1e-9);
}

// The step after the next one, set from outside: t advances by the step taken, then by the new
// one; a following step above the current one is refused (the continuum only follows down).
TEST(CouplingSide, TheStepFollowsALoweredOne) {
  const sb::Scene scene = testing::confined_bar(testing::narrow_bar(0.5, 0.25));
  auto s = bar_solver(scene, 1.0);
  const double dt = s->dt();
  s->start({});
  s->step({});
  EXPECT_DOUBLE_EQ(s->time(), dt);
  s->set_following_time_step(0.5 * dt);
  s->step({});
  EXPECT_DOUBLE_EQ(s->time(), 2 * dt);
  EXPECT_DOUBLE_EQ(s->dt(), 0.5 * dt);
  s->step({});
  EXPECT_DOUBLE_EQ(s->time(), 2.5 * dt);
  EXPECT_THROW(s->set_following_time_step(dt), std::logic_error);
}

TEST(CouplingSide, RefusesAWeightOutsideZeroToOne) {
  const sb::Scene scene = testing::confined_bar(testing::narrow_bar(0.5, 0.25));
  ensure_mpi();
  SolverOptions options;
  options.comm = MPI_COMM_SELF;
  auto solver = make_solver(scene, options);
  solver->set_energy_weight([](const dealii::Point<3>&) { return 0.0; });
  EXPECT_THROW(solver->setup(testing::hex_mesh(scene)), sb::RunError);
}

} // namespace
} // namespace sb::continuum
