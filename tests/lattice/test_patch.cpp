// Patch test (issue 3, "Verification"): homogeneous strain imposed on a gmsh tet lattice; the
// bond-virial stress of the interior against Hooke's law with the card's E and nu.
#include "lattice/elasticity_measure.hpp"
#include "lattice/spring_stiffness.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::lattice {
namespace {

constexpr double kE = 40e9, kRho = 2680;

// Hooke: sigma = lambda tr(eps) I + 2 mu eps.
struct Lame {
  double lambda, mu;
};
Lame lame(double E, double nu) {
  return {E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))};
}

class PatchTest : public ::testing::TestWithParam<double> {};

// Local alpha: the tolerance (E within 2 %, nu within 0.01). The gmsh lattice is not
// exactly isotropic, so the tolerances are the stated accuracy of the model, not round-off.
TEST_P(PatchTest, LocalAlphaReproducesHookeInTheInterior) {
  const double nu = GetParam();
  const Lattice L = test::box_lattice(12, 12, 12, 1.0, kE, nu, kRho, AlphaMode::local);
  const auto interior = interior_particles(L);
  ASSERT_GT(interior.size(), 300u);
  const MeasuredElasticity m = measure_elasticity(L, interior);
  std::printf("[patch local nu=%.2f] particles %zu interior %zu: E %.4g (err %+.2f %%) nu %.4f "
              "(err %+.4f) M_zz err %+.2f %%\n",
              nu, L.particle_count(), interior.size(), m.E, 100 * (m.E / kE - 1), m.nu, m.nu - nu,
              100 * (m.M_zz / (lame(kE, nu).lambda + 2 * lame(kE, nu).mu) - 1));
  EXPECT_NEAR(m.E / kE, 1.0, 0.02);
  EXPECT_NEAR(m.nu, nu, 0.01);
  EXPECT_NEAR(m.density / kRho, 1.0, 1e-12); // mass = rho x nodal volume, exactly
  // A cube has no preferred axis: M along x and y near the card's too. Its 420 interior
  // particles (one mesh for every nu) scatter: measured M_xx / M_yy / M_zz errors printed below,
  // -3.38 % the largest (nu 0.31, y); 4 % is that worst case plus 0.6 points, not a preferred
  // axis (a plate's is 12 points, test_cli.cpp).
  const double M = lame(kE, nu).lambda + 2 * lame(kE, nu).mu;
  std::printf("[patch local nu=%.2f] M x / y / z err %+.2f / %+.2f / %+.2f %%\n", nu,
              100 * (m.C[0][0] / M - 1), 100 * (m.C[1][1] / M - 1), 100 * (m.C[2][2] / M - 1));
  EXPECT_NEAR(m.C[0][0] / M, 1.0, 0.04);
  EXPECT_NEAR(m.C[1][1] / M, 1.0, 0.04);

  // The three named load cases against Hooke directly (same tolerance on the modulus each
  // probes): uniaxial strain (sigma_zz = (lambda + 2 mu) e, sigma_xx = lambda e), hydrostatic
  // (p = 3 K e), pure shear (sigma_xy = 2 mu eps_xy).
  const Lame h = lame(kE, nu);
  const double e = 1e-4;
  const auto sigma = [&](std::array<double, 9> G) {
    for (double& g : G)
      g *= e;
    return bond_virial_stress(L, affine_bond_forces(L, G, 1), interior);
  };
  const SymTensor uni = sigma({0, 0, 0, 0, 0, 0, 0, 0, 1});
  EXPECT_NEAR(uni[2] / ((h.lambda + 2 * h.mu) * e), 1.0, 0.03);
  EXPECT_NEAR(uni[0] / (h.lambda + 2 * h.mu) / e, h.lambda / (h.lambda + 2 * h.mu), 0.02);
  const SymTensor hyd = sigma({1, 0, 0, 0, 1, 0, 0, 0, 1});
  const double K = h.lambda + 2 * h.mu / 3;
  EXPECT_NEAR((hyd[0] + hyd[1] + hyd[2]) / 3 / (3 * K * e), 1.0, 0.02);
  const SymTensor shear = sigma({0, 0.5, 0, 0.5, 0, 0, 0, 0, 0});
  EXPECT_NEAR(shear[5] / (2 * h.mu * 0.5 * e), 1.0, 0.03);
}

INSTANTIATE_TEST_SUITE_P(PoissonRatios, PatchTest, ::testing::Values(0.0, 0.2, 0.31));

// Global alpha (Eq. 7 over the body): surface particles inflate sum l^2 / V, so the interior is
// softer. The issue measured 14 % on a 12 mm cube at d = 1 mm; we assert it is softer by more
// than the local form's error and report the figure.
TEST(PatchTest, GlobalAlphaSoftensTheBulk) {
  const double nu = 0.2;
  const Lattice L = test::box_lattice(12, 12, 12, 1.0, kE, nu, kRho, AlphaMode::global);
  const MeasuredElasticity m = measure_elasticity(L, interior_particles(L));
  std::printf("[patch global nu=%.2f] E %.4g (err %+.2f %%) nu %.4f\n", nu, m.E,
              100 * (m.E / kE - 1), m.nu);
  EXPECT_LT(m.E / kE, 0.97);
  EXPECT_NEAR(m.nu, nu, 0.02); // alpha scales k_n and k_s alike: nu is kept
}

// Eq. 5-6 inverted: the isotropic constants of (k_n, k_s, alpha) are the card's.
TEST(SpringStiffness, RoundTripsTheElasticConstants) {
  for (double nu : {0.0, 0.2, 0.31, 0.45}) {
    const SpringStiffness k = spring_stiffness(kE, nu, 1e4);
    const IsotropicConstants c = isotropic_constants(k.kn, k.ks, 1e4);
    EXPECT_NEAR(c.E / kE, 1.0, 1e-12);
    EXPECT_NEAR(c.nu, nu, 1e-12);
    EXPECT_EQ(k.ks<0, nu> 0.25);
  }
}

} // namespace
} // namespace sb::lattice
