// The `matched` alpha mode (relaxed_calibration.hpp): k_n and k_s scaled so that the calibration
// cube's relaxed M and G are the card's. Checked on the cube itself through a second, separate
// measure (measure_cube_moduli on a lattice rebuilt with the factors), and, where the match
// cannot have been fitted, on larger cubes of other meshes.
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
  // (about 12 000 particles, a mesh the match never saw). Measured: M -0.5 / -1.0 %, G +0.4 / +1.5 %
  // at nu 0.2 / 0.33, where the relaxed mode's kappa_M gives G -1.1 / -5.3 % on the same cube.
  // 2.5 %: a 16 d cube's axes scatter by +-1 % and its held surface still stiffens it by about
  // 0.5 %; the bound separates the two modes' G at nu 0.33.
  const Mesh match_cube = calibration_cube_mesh(1e-3, kCache, kMatchCubeCells, 1);
  const Mesh big = calibration_cube_mesh(1e-3, kCache, 24, 2);
  for (double nu : {0.2, 0.33}) {
    const CubeModuli c = moduli(big, nu, match_card_moduli(match_cube, nu, 2));
    std::printf("[match nu=%.2f -> 24 d r2] M %+.2f %%, G %+.2f %%\n", nu,
                100 * (c.M_relaxed_mean() - 1), 100 * (c.G_relaxed_mean() - 1));
    EXPECT_NEAR(c.M_relaxed_mean(), 1.0, 0.025) << nu;
    EXPECT_NEAR(c.G_relaxed_mean(), 1.0, 0.025) << nu;
  }
}

TEST(ModulusMatch, AtAQuarterThereAreNoShearSpringsAndOnlyMIsMatched) {
  // Eq. 6: k_s = 0 at nu = 1/4, so the shear factor stays 1 and G is what the normal springs
  // give with M matched.
  const Mesh cube = calibration_cube_mesh(1e-3, kCache, 10, 1);
  const ModulusMatch m = match_card_moduli(cube, 0.25, 2);
  EXPECT_EQ(m.ks_factor, 1.0);
  EXPECT_NEAR(moduli(cube, 0.25, m).M_relaxed_mean(), 1.0, 2e-4);
}

} // namespace
} // namespace sb::lattice
