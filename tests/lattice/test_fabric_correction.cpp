// lattice.fabric = "axial" (fabric_correction.hpp): the closed-form fit of c (1 + a P2(n_z)) from
// bond sums, checked through the independent path users see: the bond-virial stiffness of the
// interior under affine strains, computed by the run's strain and bond kernels
// (elasticity_measure.hpp).
#include "lattice/elasticity_measure.hpp"
#include "lattice/fabric_correction.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::lattice {
namespace {

constexpr double kE = 40e9, kRho = 2680;

// A cube lattice made stiff along z by hand: every spring times 1 + 0.3 n_z^2 (M_zz about 13 %
// above the plane). After the correction the interior's virial M along z is the mean of x and y,
// and the mean of the three is what it was. The fit sums the affine deformations exactly; the
// virial takes the shear springs' from each particle's least-squares strain, whose stencil is
// stored in float (sum d (x) g = I to about 1e-7, lattice.hpp): 1e-6 is that. A wrong share, a
// missing k_s term or a wrong sign of a moves these ratios by 1e-3 or more.
TEST(FabricCorrection, MakesTheInteriorsAxialModulusItsInPlaneOne) {
  Lattice L = test::box_lattice(12, 12, 12, 1.0, kE, 0.2, kRho, AlphaMode::local);
  for (std::size_t b = 0; b < L.bond_count(); ++b) {
    const double nz = L.bonds.normal(b)[2], g = 1 + 0.3 * nz * nz;
    L.bonds.kn[b] *= g;
    L.bonds.ks[b] *= g;
  }
  const std::vector<int> interior = interior_particles(L, 0);
  ASSERT_GE(interior.size(), kFabricMinInteriorParticles);
  const MeasuredElasticity before = measure_elasticity(L, interior);
  const double plane_before = 0.5 * (before.C[0][0] + before.C[1][1]);
  EXPECT_GT(before.C[2][2] / plane_before, 1.08); // the hand-made anisotropy is there

  const std::vector<FabricCorrection> f = correct_axial_fabric(L);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].interior);
  EXPECT_FALSE(f[0].refused);
  EXPECT_EQ(f[0].a, f[0].a_fit);
  EXPECT_LT(f[0].a, 0); // springs along z softened
  const MeasuredElasticity after = measure_elasticity(L, interior);
  const double plane_after = 0.5 * (after.C[0][0] + after.C[1][1]);
  EXPECT_NEAR(after.C[2][2] / plane_after, 1.0, 1e-6);
  const double mean_before = (before.C[0][0] + before.C[1][1] + before.C[2][2]) / 3;
  const double mean_after = (after.C[0][0] + after.C[1][1] + after.C[2][2]) / 3;
  EXPECT_NEAR(mean_after / mean_before, 1.0, 1e-6);
  // The report's figures are the same moduli over the mean as built.
  EXPECT_NEAR(f[0].M_before[2], before.C[2][2] / mean_before, 1e-6);
  EXPECT_NEAR(f[0].M_after[2], after.C[2][2] / mean_before, 1e-6);
}

// A fit that would take half a spring's stiffness or more is no small correction: the body is
// left as built and reported as refused, with the a it asked for (here springs x (1 + 20 n_z^8):
// M_zz several times M_xx).
TEST(FabricCorrection, LeavesABodyThatWouldNeedALargeFactorAsBuilt) {
  Lattice L = test::box_lattice(12, 12, 12, 1.0, kE, 0.2, kRho, AlphaMode::local);
  for (std::size_t b = 0; b < L.bond_count(); ++b)
    L.bonds.kn[b] *= 1 + 20 * std::pow(L.bonds.normal(b)[2], 8);
  const auto kn = L.bonds.kn;
  const std::vector<FabricCorrection> f = correct_axial_fabric(L);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(f[0].refused);
  EXPECT_LE(f[0].a_fit, -kFabricMaxA); // it would have softened the springs along z by half
  EXPECT_GT(f[0].M_before[2], 1.5);    // and the as-built anisotropy is still reported
  EXPECT_EQ(f[0].a, 0.0);
  EXPECT_EQ(f[0].c, 1.0);
  EXPECT_EQ(L.bonds.kn, kn);
}

} // namespace
} // namespace sb::lattice
