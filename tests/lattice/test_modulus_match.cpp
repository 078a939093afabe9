// The `matched` alpha mode (relaxed_calibration.hpp): k_n and k_s scaled so that the calibration
// cube's relaxed M and G are the card's. Checked on the cube itself through measure_cube_moduli on
// a lattice rebuilt with the factors (the fields, card energies and volume are the match's own;
// what this checks is the Newton loop and the factors' way through build_lattice), and, where the
// match cannot have been fitted, on a larger cube of another mesh.
#include "lattice/lattice_build.hpp"
#include "lattice/relaxed_calibration.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace sb::lattice {
namespace {

const std::filesystem::path kCache = std::filesystem::path(SB_BINARY_DIR) / "test_mesh_cache";
constexpr double kE = 1e10;

CubeModuli moduli(const Mesh& cube, double nu, const ModulusMatch& m) {
  const BodyElastic body{"cube", 1000.0, kE, nu, m.kn_factor, m.ks_factor};
  return measure_cube_moduli(build_lattice(cube, {body}, AlphaMode::local), kE, nu, 2);
}

TEST(ModulusMatch, TheMatchedCubesRelaxedModuliAreTheCards) {
  // The match stops once both energies are within 1e-4 of the card's (its relaxations at a
  // residual of 1e-8); the second measure relaxes to 1e-9, so 2e-4 covers the two.
  const Mesh cube = calibration_cube_mesh(1e-3, kCache, 10, 1);
  for (double nu : {0.2, 0.33}) {
    const ModulusMatch m = match_card_moduli(cube, nu, 2);
    const CubeModuli c = moduli(cube, nu, m);
    std::printf(
        "[match nu=%.2f] k_n x %.4f, k_s x %.4f (%d Newton steps): M %+.5f %%, G %+.5f %%\n", nu,
        m.kn_factor, m.ks_factor, m.newton_steps, 100 * (c.M_relaxed_mean() - 1),
        100 * (c.G_relaxed_mean() - 1));
    EXPECT_NEAR(c.M_relaxed_mean(), 1.0, 2e-4) << nu;
    EXPECT_NEAR(c.G_relaxed_mean(), 1.0, 2e-4) << nu;
    EXPECT_LE(m.newton_steps, 4) << nu;
    // Both families move, and not together (one factor on E could not match both).
    EXPECT_GT(std::abs(m.ks_factor / m.kn_factor - 1), 0.1) << nu;
  }
}

TEST(ModulusMatch, TheFactorsCarryOverToALargerCubeOfAnotherMesh) {
  // Factors of the 16 d cube the scenes use (realization 1) on a 24 d cube of realization 2
  // (about 12 000 particles, a mesh the match never saw), beside what the relaxed mode's kappa_M
  // of its 10 d cube and a match on that 10 d cube give there. Measured (nu 0.2 / 0.33): matched
  // on 16 d M -0.5 / -1.0 %, G +0.4 / +1.5 %; matched on 10 d M -1.8 / -3.2 %, G +0.2 / +2.3 %
  // (the small cube's held surface, matched away, leaves the bulk soft: why kMatchCubeCells is
  // 16); relaxed M -0.6 / -0.1 %, G -1.1 / -5.3 %. 2.5 %: a 16 d cube's axes scatter by +-1 % and
  // its held surface still stiffens it by about 0.5 %; at nu 0.33 it separates the two modes' G.
  const Mesh match_cube = calibration_cube_mesh(1e-3, kCache, kMatchCubeCells, 1);
  const Mesh small = calibration_cube_mesh(1e-3, kCache, kRelaxCubeCells, 1);
  const Mesh big = calibration_cube_mesh(1e-3, kCache, 24, 2);
  for (double nu : {0.2, 0.33}) {
    const CubeModuli c = moduli(big, nu, match_card_moduli(match_cube, nu, 2));
    const CubeModuli c10 = moduli(big, nu, match_card_moduli(small, nu, 2));
    const double kappa = measure_relaxation(small, nu, 2).kappa_M;
    ModulusMatch relaxed;
    relaxed.kn_factor = relaxed.ks_factor = 1 / kappa;
    const CubeModuli cr = moduli(big, nu, relaxed);
    std::printf("[24 d r2, nu=%.2f] matched (16 d) M %+.2f %%, G %+.2f %%; matched (10 d) M "
                "%+.2f %%, G %+.2f %%; relaxed M %+.2f %%, G %+.2f %%\n",
                nu, 100 * (c.M_relaxed_mean() - 1), 100 * (c.G_relaxed_mean() - 1),
                100 * (c10.M_relaxed_mean() - 1), 100 * (c10.G_relaxed_mean() - 1),
                100 * (cr.M_relaxed_mean() - 1), 100 * (cr.G_relaxed_mean() - 1));
    EXPECT_NEAR(c.M_relaxed_mean(), 1.0, 0.025) << nu;
    EXPECT_NEAR(c.G_relaxed_mean(), 1.0, 0.025) << nu;
    if (nu > 0.3) EXPECT_LT(cr.G_relaxed_mean(), 1.0 - 0.025); // what the match is for
  }
}

TEST(ModulusMatch, AtAQuarterThereAreNoShearSpringsAndOnlyMIsMatched) {
  // Eq. 6: k_s = 0 at nu = 1/4, so the shear factor stays 1 and G is what the normal springs
  // give with M matched.
  const Mesh cube = calibration_cube_mesh(1e-3, kCache, 10, 1);
  const ModulusMatch m = match_card_moduli(cube, 0.25, 2);
  const CubeModuli c = moduli(cube, 0.25, m);
  EXPECT_NEAR(c.M_relaxed_mean(), 1.0, 2e-4);
  // G is left where the normal springs put it, and the match reports it as it is.
  EXPECT_NEAR(m.G_error, c.G_relaxed_mean() - 1, 2e-4);
  EXPECT_GT(std::abs(m.G_error), 1e-3);
}

} // namespace
} // namespace sb::lattice
