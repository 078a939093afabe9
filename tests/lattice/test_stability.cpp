// A run that goes unstable stops with one RunError that names the step, the time, the particle,
// its body and what to change, and nothing non-finite leaves the solver.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"
#include "workbench/base/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace sb::lattice {
namespace {

TEST(Stability, ATooLargeStepStopsWithOneLineNamingWhereAndWhat) {
  Lattice L = test::box_lattice(4, 4, 4, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  SolverSettings s;
  s.dt_safety = 3.0; // 1.5 x past the stability limit of the bound
  s.velocity_limit = 100.0;
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  const std::vector<double> v = test::random_velocities(n, 1);
  solver.start(v);
  std::string what;
  try {
    for (int k = 0; k < 100000; ++k)
      solver.step();
  } catch (const RunError& e) {
    what = e.what();
  }
  ASSERT_FALSE(what.empty()) << "no instability detected";
  EXPECT_NE(what.find("unstable at step"), std::string::npos) << what;
  EXPECT_NE(what.find("body 'block'"), std::string::npos) << what;
  EXPECT_NE(what.find("dt_safety"), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  for (double x : solver.velocity())
    EXPECT_TRUE(std::isfinite(x)); // caught before anything overflowed
}

} // namespace
} // namespace sb::lattice
