// A run that records the per-bond forces of a few bonds only (what a scene's gauges read,
// Solver::record_bond_forces) against one that records every bond: the sweep computes the same
// forces either way and only stores fewer, so the recorded bonds' f_n and f_s and the whole
// motion must be bit for bit the same; a bond that is not recorded is refused, not read from
// another row.
#include "lattice/lattice_solver.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <stdexcept>

namespace sb::lattice {
namespace {

struct Recorded {
  std::vector<double> u, forces; // displacement; f_n, f_s of the watched bonds
};

Recorded run(const std::vector<int>& watched, bool record_only_those) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  SolverSettings s;
  s.shear_form = ShearForm::conservative;
  s.threads = 2;
  LawParameters p; // a law with history that yields and breaks (as in test_thread_partition.cpp)
  p.uc1 = 2e-7;
  p.uc2 = 1e-6;
  p.beta_c1 = 0.5;
  p.un_star = 4e-7;
  auto groups = make_bond_groups(L, {"hydro"}, {p});
  Solver solver(std::move(L), std::move(groups), {}, s);
  if (record_only_those) solver.record_bond_forces(watched);
  std::vector<double> v = test::random_velocities(n, 3);
  for (double& x : v)
    x *= 1.5; // m/s: some bonds yield and break (172 of 1859)
  solver.start(v);
  for (int k = 0; k < 200; ++k)
    solver.step();
  EXPECT_GT(solver.groups()[0]->broken_count(), 0u);
  std::printf("broken bonds: %zu of %zu\n", solver.groups()[0]->broken_count(),
              solver.lattice().bond_count());
  Recorded r{solver.displacement(), {}};
  for (int b : watched) {
    r.forces.push_back(solver.bond_forces().fn(b));
    for (int a = 0; a < 3; ++a)
      r.forces.push_back(solver.bond_forces().fs(b)[a]);
  }
  return r;
}

TEST(RecordedBondForces, AFewRecordedBondsGetTheForcesEveryBondRecordingGives) {
  const std::vector<int> watched = {0, 7, 7, 100, 311, 5}; // unsorted, one twice
  const Recorded all = run(watched, false), few = run(watched, true);
  ASSERT_EQ(all.forces.size(), few.forces.size());
  double largest = 0;
  for (std::size_t k = 0; k < all.forces.size(); ++k) {
    EXPECT_EQ(all.forces[k], few.forces[k]) << "entry " << k;
    largest = std::max(largest, std::abs(all.forces[k]));
  }
  EXPECT_GT(largest, 0.0); // the bonds carry force: the comparison is not of zeros
  EXPECT_EQ(all.u, few.u);
}

TEST(RecordedBondForces, ABondNotRecordedIsRefused) {
  BondForces f;
  f.record(10, {2, 4});
  EXPECT_NO_THROW(f.fn(4));
  EXPECT_THROW(f.fn(3), std::logic_error);
  EXPECT_THROW(f.fs(10), std::logic_error);
  EXPECT_THROW(f.record(10, {10}), std::logic_error);
}

} // namespace
} // namespace sb::lattice
