// The bond sweep's split between threads (lattice/thread_partition.hpp): every bond is updated
// exactly once, by the thread that owns both its particles or after the threads (a cross bond),
// and the forces do not depend on the thread count beyond the order of the floating-point sums.
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/thread_partition.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sb::lattice {
namespace {

// Counts, per bond, how often the split hands it out: in a thread's segments with j owned by
// that thread, or in the cross list.
std::vector<int> hand_outs(const Bonds& B, std::size_t begin, std::size_t end, const BondSplit& s) {
  std::vector<int> count(B.size(), 0);
  for (const auto& segments : s.segments)
    for (const auto& seg : segments)
      for (long b = seg.begin; b < seg.end; ++b)
        if (B.j[b] < seg.owned_end) ++count[b];
  for (int b : s.cross)
    ++count[b];
  for (std::size_t b = 0; b < B.size(); ++b)
    if (b < begin || b >= end) EXPECT_EQ(count[b], 0) << "bond " << b << " outside the range";
  return count;
}

TEST(ThreadPartition, EveryBondOfARangeIsHandedOutOnce) {
  // Two runs sorted by i (bodies one after the other, as the lattice stores them), on 4 threads.
  Bonds B;
  for (int i = 0; i < 40; ++i)
    for (int j = i + 1; j < std::min(40, i + 7); j += 2)
      B.i.push_back(i), B.j.push_back(j);
  const std::size_t first_run = B.size();
  for (int i = 3; i < 37; i += 3)
    B.i.push_back(i), B.j.push_back(i + 3);
  const ThreadPartition part = ThreadPartition::balanced(B, 40, 4);
  ASSERT_EQ(part.threads(), 4);
  EXPECT_EQ(part.first.front(), 0);
  EXPECT_EQ(part.first.back(), 40);
  EXPECT_TRUE(std::is_sorted(part.first.begin(), part.first.end()));
  const BondSplit s = BondSplit::make(B, 0, B.size(), part);
  // A thread's segments hold only bonds whose i it owns, and it keeps those whose j it owns:
  // what rules out two threads writing one particle.
  for (int t = 0; t < part.threads(); ++t)
    for (const auto& seg : s.segments[t]) {
      EXPECT_EQ(seg.owned_end, part.first[t + 1]);
      for (long b = seg.begin; b < seg.end; ++b) {
        EXPECT_GE(B.i[b], part.first[t]) << "bond " << b << ", thread " << t;
        EXPECT_LT(B.i[b], part.first[t + 1]) << "bond " << b << ", thread " << t;
      }
    }
  EXPECT_GT(s.cross.size(), 0u);
  const std::vector<int> count = hand_outs(B, 0, B.size(), s);
  for (std::size_t b = 0; b < B.size(); ++b)
    EXPECT_EQ(count[b], 1) << "bond " << b;
  // The cross bonds are exactly those whose ends two threads own.
  const auto owner = [&](int p) {
    return std::upper_bound(part.first.begin(), part.first.end(), p) - part.first.begin() - 1;
  };
  std::size_t crossing = 0;
  for (std::size_t b = 0; b < B.size(); ++b)
    crossing += owner(B.i[b]) != owner(B.j[b]);
  EXPECT_EQ(s.cross.size(), crossing);
  // A sub-range (the second run alone) is split on its own.
  const BondSplit t = BondSplit::make(B, first_run, B.size(), part);
  const std::vector<int> c2 = hand_outs(B, first_run, B.size(), t);
  for (std::size_t b = first_run; b < B.size(); ++b)
    EXPECT_EQ(c2[b], 1) << "bond " << b;
}

// The bonded force at a random displacement for 1 to 5 threads: only the order of each
// particle's sum changes (the thread's own bonds first, the cross bonds after), so they agree
// to round-off: 1e-13 of the largest force is a few hundred ulps.
TEST(ThreadPartition, BondedForcesDoNotDependOnTheThreadCount) {
  const Lattice L = test::box_lattice(9, 8, 7, 1.0, 40e9, 0.2, 2680);
  const std::vector<double> u = test::random_velocities(L.particle_count(), 3); // as metres
  for (ShearForm form : {ShearForm::conservative, ShearForm::paper, ShearForm::none}) {
    std::vector<double> f1(u.size());
    ElasticOperator(L, form, 1).apply(u.data(), f1.data());
    for (int threads : {2, 3, 5}) {
      std::vector<double> f(u.size());
      ElasticOperator(L, form, threads).apply(u.data(), f.data());
      EXPECT_LT(test::max_rel_diff(f, f1), 1e-13) << shear_form_name(form) << ", " << threads;
    }
  }
}

// A yielding, breaking hydro lattice stepped on 1 and 3 threads: the law history advances once
// per bond and step on both (same broken bonds and yielded-particle flags, same dissipation to
// round-off), and the motion
// agrees to 1e-9 after 200 steps (round-off seeds differences of 1e-16 that the yields amplify,
// far below any physical figure).
TEST(ThreadPartition, AHydroRunIsTheSameOnOneAndThreeThreads) {
  const auto run = [](int threads) {
    // nu = 0.3: negative shear springs, which the law switches off near yielded bonds (the
    // flags of the previous update, set after the sweep): that bookkeeping is compared too.
    Lattice L = test::box_lattice(7, 7, 7, 1.0, 40e9, 0.3, 2680);
    const std::size_t n = L.particle_count();
    LawParameters p;
    p.uc1 = 2e-7; // compressions of this much yield ...
    p.uc2 = 1e-6;
    p.beta_c1 = 0.5;
    p.un_star = 4e-7; // ... and stretches of this much break
    SolverSettings s;
    s.threads = threads;
    auto groups = make_bond_groups(L, {"hydro"}, {p});
    Solver solver(std::move(L), std::move(groups), {}, s);
    std::vector<double> v = test::random_velocities(n, 17);
    for (double& x : v)
      x *= 5.0; // m/s
    solver.start(v);
    for (int k = 0; k < 200; ++k)
      solver.step();
    return std::make_tuple(solver.displacement(), solver.groups()[0]->broken_count(),
                           solver.energy().dissipated);
  };
  const auto [u1, broken1, diss1] = run(1);
  const auto [u3, broken3, diss3] = run(3);
  ASSERT_GT(broken1, 0u) << "the run must break bonds to test the law history";
  ASSERT_GT(diss1, 0.0);
  EXPECT_EQ(broken3, broken1);
  EXPECT_NEAR(diss3, diss1, 1e-9 * diss1);
  EXPECT_LT(test::max_rel_diff(u3, u1), 1e-9);
}

} // namespace
} // namespace sb::lattice
