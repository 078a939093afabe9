// The bonds' geometry and stiffnesses are stored in single precision (lattice.hpp's BondScalar)
// and every sum over them is taken in double. Checked here against double precision on a lattice
// whose bonds point every way (a box mesh with its nodes jittered):
//  - each stored n and l is the double value computed from the reference positions, rounded once
//    (|stored - exact| <= 2^-24 |exact|, the rounding of one float);
//  - the normal-spring forces of the solver's pass (which widens each stored value) against the
//    same forces summed here in double with n and l taken from the positions: per particle the two
//    differ by at most the rounding of n (each component 2^-24 relative, entering both the
//    deformation and the direction) summed over its bonds. That bound would also admit a float
//    accumulator: what shows the sums are double is the solver's energy conservation to 1e-9
//    over hundreds of steps (test_measured_time_step.cpp; float sums drift ~1e-7).
// The stiffnesses are not checked here: the lattice keeps no double k to compare with (each k is
// the calibration's double rounded once, lattice_build.cpp).
#include "lattice/force_gather.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace sb::lattice {
namespace {

constexpr double kFloatRounding = 0x1p-24; // half an ulp of 1 in single precision

Lattice jittered_box() {
  Mesh mesh = test::box_mesh(6, 6, 6, 1.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-0.2e-3, 0.2e-3); // a fifth of the spacing
  for (Vec3& x : mesh.nodes)
    for (double& c : x)
      c += U(rng);
  return build_lattice(mesh, {{"block", 2680, 40e9, 0.2}}, AlphaMode::local);
}

TEST(SinglePrecisionBonds, TheStoredGeometryIsTheDoubleGeometryRoundedOnce) {
  const Lattice L = jittered_box();
  const std::vector<double>& X = L.particles.position;
  int off_axis = 0; // components a float cannot hold exactly (so the test sees roundings)
  for (std::size_t b = 0; b < L.bond_count(); ++b) {
    const auto [d, l] = reference_bond(X, L.bonds.i[b], L.bonds.j[b]);
    ASSERT_LE(std::abs(L.bonds.length(b) - l), kFloatRounding * l) << "bond " << b;
    const auto n = L.bonds.normal(b);
    for (int a = 0; a < 3; ++a) {
      const double exact = d[a] / l;
      ASSERT_LE(std::abs(n[a] - exact), kFloatRounding * std::abs(exact)) << "bond " << b;
      off_axis += n[a] != exact;
    }
  }
  EXPECT_GT(off_axis, static_cast<int>(L.bond_count())); // over a third of them were rounded
}

TEST(SinglePrecisionBonds, TheForcesAreTheDoubleForcesToTheRoundingOfTheNormals) {
  const Lattice L = jittered_box();
  const std::size_t n3 = 3 * L.particle_count();
  const std::vector<double> u = test::random_velocities(L.particle_count(), 13); // as a field, m
  std::vector<double> force(n3), scratch;
  linear_normal_spring_forces(L, u.data(), force.data(), scratch, 1);

  // The same forces in double: F_i = sum_b k_n ((u_j - u_i) . n) n with n from the positions.
  const std::vector<double>& X = L.particles.position;
  std::vector<double> exact(n3, 0.0), bound(n3 / 3, 0.0);
  for (std::size_t b = 0; b < L.bond_count(); ++b) {
    const int i = L.bonds.i[b], j = L.bonds.j[b];
    const auto [d, l] = reference_bond(X, i, j);
    double delta = 0, du = 0;
    for (int a = 0; a < 3; ++a) {
      delta += (u[3 * j + a] - u[3 * i + a]) * d[a] / l;
      du += std::abs(u[3 * j + a] - u[3 * i + a]);
    }
    const double kn = L.bonds.kn[b];
    for (int a = 0; a < 3; ++a) {
      exact[3 * i + a] += kn * delta * d[a] / l;
      exact[3 * j + a] -= kn * delta * d[a] / l;
    }
    // n's rounding enters delta (|du|_1 2^-24) and the direction (|delta| 2^-24 <= same); 4x for
    // the double sums' own rounding and slack.
    const double e = 4 * kFloatRounding * std::abs(kn) * du;
    bound[i] += e;
    bound[j] += e;
  }
  double worst = 0; // the largest difference as a fraction of its bound
  for (std::size_t k = 0; k < n3; ++k) {
    ASSERT_LE(std::abs(force[k] - exact[k]), bound[k / 3]) << "component " << k;
    worst = std::max(worst, std::abs(force[k] - exact[k]) / bound[k / 3]);
  }
  std::printf("[single precision bonds] largest force difference: %.3f of its bound\n", worst);
  // The float normals do show (double storage would leave ~1e-8 of the bound: the sums' rounding),
  // so the bound is tested against a real rounding.
  EXPECT_GT(worst, 1e-3);
}

} // namespace
} // namespace sb::lattice
