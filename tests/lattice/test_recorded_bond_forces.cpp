// A run that records the per-bond forces of a few bonds only (what a scene's gauges read,
// Solver::record_bond_forces) against one that records every bond: the sweep computes the same
// forces either way and only stores fewer, so the recorded bonds' f_n and f_s and the whole
// motion must be bit for bit the same; a bond that is not recorded is refused, not read from
// another row.
#include "lattice/lattice_solver.hpp"
#include "lattice/thread_partition.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sb::lattice {
namespace {

struct Recorded {
  std::vector<double> u, forces; // displacement; f_n, f_s of the watched bonds
  std::size_t broken = 0;
  bool fused = false;
};

// The watched bonds: the first and last, a few in between (unsorted, one twice) and a bond
// across the two threads' particle ranges (updated after the threads, by one: the other store).
std::vector<int> watched_bonds(const Lattice& L) {
  const int nb = static_cast<int>(L.bond_count());
  std::vector<int> w = {nb - 1, 0, 7, 7, nb / 2, 5};
  const int cut = ThreadPartition::balanced(L.bonds, L.particle_count(), 2).first[1];
  for (int b = 0; b < nb; ++b)
    if (L.bonds.i[b] < cut && L.bonds.j[b] >= cut) {
      w.push_back(b);
      break;
    }
  EXPECT_EQ(w.size(), 7u) << "no bond crosses the threads' cut";
  return w;
}

// law "hydro" with conservative shear (the general per-bond sweep), or "elastic" without shear
// springs on 2 threads (the fused pass: the per-bond forces swept only when asked for).
Recorded run(const std::string& law, bool record_only_watched) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  const std::vector<int> watched = watched_bonds(L);
  SolverSettings s;
  s.shear_form = law == "hydro" ? ShearForm::conservative : ShearForm::none;
  s.threads = 2;
  LawParameters p; // a law with history that yields and breaks (as in test_thread_partition.cpp)
  p.uc1 = 2e-7;
  p.uc2 = 1e-6;
  p.beta_c1 = 0.5;
  p.un_star = 4e-7;
  auto groups = make_bond_groups(L, {law}, {p});
  Solver solver(std::move(L), std::move(groups), {}, s);
  if (record_only_watched) solver.record_bond_forces(watched);
  std::vector<double> v = test::random_velocities(n, 3);
  for (double& x : v)
    x *= 1.5; // m/s: some hydro bonds yield and break (172 of 1859)
  solver.start(v);
  for (int k = 0; k < 200; ++k)
    solver.step();
  Recorded r{
      solver.displacement(), {}, solver.groups()[0]->broken_count(), solver.fused_linear_springs()};
  for (int b : watched) {
    r.forces.push_back(solver.bond_forces().fn(b));
    for (int a = 0; a < 3; ++a)
      r.forces.push_back(solver.bond_forces().fs(b)[a]);
  }
  EXPECT_THROW(solver.record_bond_forces(watched), std::logic_error); // after start()
  return r;
}

TEST(RecordedBondForces, AFewRecordedBondsGetTheForcesEveryBondRecordingGives) {
  for (const std::string law : {"hydro", "elastic"}) {
    const Recorded all = run(law, false), few = run(law, true);
    std::printf("%s: broken bonds %zu, fused pass %d\n", law.c_str(), few.broken, few.fused);
    EXPECT_EQ(few.fused, law == "elastic");
    if (law == "hydro") EXPECT_GT(few.broken, 0u); // the law history is exercised
    ASSERT_EQ(all.forces.size(), few.forces.size());
    double largest = 0;
    for (std::size_t k = 0; k < all.forces.size(); ++k) {
      EXPECT_EQ(all.forces[k], few.forces[k]) << law << ", entry " << k;
      largest = std::max(largest, std::abs(all.forces[k]));
    }
    EXPECT_GT(largest, 0.0) << law; // the bonds carry force: the comparison is not of zeros
    EXPECT_EQ(all.u, few.u) << law;
  }
}

TEST(RecordedBondForces, ABondNotRecordedIsRefused) {
  BondForces f;
  EXPECT_THROW(f.fn(0), std::logic_error); // no sweep has laid out the rows yet
  f.record(10, {2, 4});
  EXPECT_NO_THROW(f.fn(4));
  EXPECT_THROW(f.fn(3), std::logic_error);
  EXPECT_THROW(f.fs(10), std::logic_error);
  EXPECT_THROW(f.record(10, {10}), std::logic_error);
  f.record(10, {}); // nothing recorded: no map held, every bond refused
  EXPECT_TRUE(f.recorded.empty());
  EXPECT_THROW(f.fn(0), std::logic_error);
}

TEST(RecordedBondForces, RowsFollowBondOrderAcrossTheMapsWords) {
  // Bonds named out of order and twice, over four 64-bond words, with words holding several
  // recorded bonds and the first and last bit of a word set: one row each, in bond order (by
  // hand: 0 -> 0, 3 -> 1, 63 -> 2, 64 -> 3, 127 -> 4, 128 -> 5, 130 -> 6, 199 -> 7), and their
  // neighbours refused.
  BondForces f;
  f.record(200, {130, 3, 64, 3, 199, 63, 127, 128, 0});
  EXPECT_EQ(f.packed.size(), 32u);
  EXPECT_TRUE(f.sized_for(200));
  EXPECT_FALSE(f.sized_for(201));
  const std::size_t bonds[] = {0, 3, 63, 64, 127, 128, 130, 199};
  for (std::size_t r = 0; r < 8; ++r)
    EXPECT_EQ(f.row(bonds[r]), r) << bonds[r];
  for (std::size_t b : {1u, 2u, 4u, 62u, 65u, 126u, 129u, 131u, 198u, 200u})
    EXPECT_THROW(f.row(b), std::logic_error) << b;
  const BondForces::RowMap map = f.row_map();
  EXPECT_EQ(map(62), -1);
  EXPECT_EQ(map(130), 6);
}

} // namespace
} // namespace sb::lattice
