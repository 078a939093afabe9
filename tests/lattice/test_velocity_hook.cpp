// The lattice solver's side of a coupled run (lattice_solver.hpp): the velocity hook between the
// kick and the drift, and the time-step limit, on the 6 mm box lattice.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"
#include "workbench/base/error.hpp"

#include <gtest/gtest.h>

namespace sb::lattice {
namespace {

Solver box_solver() {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  SolverSettings s;
  s.shear_form = ShearForm::conservative;
  s.single_pass_network = false;
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  return Solver(std::move(L), std::move(groups), {}, s);
}

// A hook that changes nothing leaves the step as it was: the split kick / drift adds 0 x v and
// then dt x v to u, the same numbers the fused pass adds, so the runs agree to the last bit.
TEST(VelocityHook, AHookThatChangesNothingKeepsTheStep) {
  Solver hooked = box_solver(), plain = box_solver();
  int calls = 0;
  hooked.set_velocity_hook([&](std::vector<double>&) { ++calls; });
  const auto v = test::random_velocities(plain.lattice().particle_count(), 3);
  hooked.start(v);
  plain.start(v);
  for (int k = 0; k < 100; ++k) {
    hooked.step();
    plain.step();
  }
  EXPECT_EQ(calls, 100);
  EXPECT_EQ(hooked.displacement(), plain.displacement());
  EXPECT_EQ(hooked.velocity(), plain.velocity());
}

// The hook gets v(n+1/2) before the drift: a hook that stops every particle leaves u where it was.
TEST(VelocityHook, TheDriftUsesTheHooksVelocity) {
  Solver s = box_solver();
  s.start(test::random_velocities(s.lattice().particle_count(), 4));
  s.step();
  const std::vector<double> u = s.displacement();
  s.set_velocity_hook([](std::vector<double>& v) { std::fill(v.begin(), v.end(), 0.0); });
  s.step();
  EXPECT_EQ(s.displacement(), u);
}

TEST(VelocityHook, LimitTimeStepOnlyLowers) {
  Solver s = box_solver();
  const double dt = s.dt();
  s.limit_time_step(2 * dt);
  EXPECT_EQ(s.dt(), dt);
  s.limit_time_step(0.5 * dt);
  EXPECT_EQ(s.dt(), 0.5 * dt);
  EXPECT_THROW(s.limit_time_step(0.0), InputError);
}

} // namespace
} // namespace sb::lattice
