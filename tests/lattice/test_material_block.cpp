// The lattice half of `shockbench material`: a block of a body's lattice driven along a strain
// path. Its stress (from the boundary's reactions) against a second measure of the same block
// (the relaxed elastic energy), against Hooke with the card's constants (the lattice's own
// accuracy), and a damaging law's secant unloading.
#include "lattice/material_block.hpp"
#include "lattice/relaxed_calibration.hpp"
#include "lattice/static_relaxation.hpp"
#include "workbench/input/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::lattice {
namespace {

Scene scene_with(const std::string& material, const std::string& law) {
  Scene s;
  Body b;
  b.name = "specimen";
  b.material = read_material_card(std::filesystem::path(SB_SOURCE_DIR) / "cases" / "materials" /
                                  (material + ".toml"));
  b.elastic_set = b.material.default_elastic_set;
  b.elastic = b.material.elastic_set(b.elastic_set);
  b.lattice_law = law;
  s.bodies.push_back(b);
  return s;
}

const std::filesystem::path kCache = std::filesystem::path(SB_BINARY_DIR) / "test_mesh_cache";

TEST(MaterialBlock, ReactionStressIsTheRelaxedEnergyModulusAndUnloadsToZero) {
  const Scene s = scene_with("marble", "elastic");
  MaterialBlock block = build_material_block(s, s.bodies[0], kCache, 1, kRelaxCubeCells, 1);
  const double e = 1e-3;
  const auto c =
      drive_material_block(block, StrainPathKind::uniaxial_strain, strain_schedule(e, 1e4, 10), 1);
  // Second measure: the relaxed elastic energy of the same block, M = 2 U / (V e^2).
  const Lattice& L = block.lattice;
  std::vector<double> u(3 * L.particle_count());
  double V = 0;
  for (std::size_t p = 0; p < L.particle_count(); ++p) {
    u[3 * p + 2] = -e * L.particles.position[3 * p + 2];
    V += L.particles.volume[p];
  }
  ElasticOperator K(L, block.shear_form);
  const RelaxationResult r = relax_free_particles(K, L.particles.on_surface, u, 1e-10, 5000);
  ASSERT_TRUE(r.converged);
  const double M_energy = 2 * r.energy / (V * e * e);
  const double M_reaction = -c[10].stress[2] / e;
  std::printf("[material block] M reaction %.6g, energy %.6g, card %.6g Pa\n", M_reaction, M_energy,
              constrained_modulus(s.bodies[0].elastic));
  // The virial theorem makes them equal in equilibrium; 1e-4 covers the relaxation tolerances.
  EXPECT_NEAR(M_reaction / M_energy, 1.0, 1e-4);
  for (int k = 1; k <= 10; ++k) // linear on loading
    EXPECT_NEAR(c[k].stress[2] / c[k].strain, c[10].stress[2] / e, 1e-6 * M_reaction);
  EXPECT_NEAR(c[20].stress[2], 0.0, 1e-9 * M_reaction * e);
}

TEST(MaterialBlock, ElasticBlocksAgreeWithHookeWithinTheLatticesAccuracy) {
  // Three lattices (realizations 1-3). The relaxed calibration gives the card's M only on
  // average over realizations and directions: measured +2.0 ... +4.5 % on uniaxial strain and
  // -1 ... +2 % on shear for d = 1 mm (README "Material-point driver"); the mean within 5 % is
  // the lattice's stated accuracy, not round-off.
  const Scene s = scene_with("marble", "elastic");
  const ElasticSet& el = s.bodies[0].elastic;
  const double mu = el.E / (2 * (1 + el.nu));
  double M = 0, G = 0;
  for (long r = 1; r <= 3; ++r) {
    MaterialBlock block = build_material_block(s, s.bodies[0], kCache, r, kRelaxCubeCells, 1);
    const auto uni = drive_material_block(block, StrainPathKind::uniaxial_strain,
                                          strain_schedule(1e-3, 1e4, 1), 1);
    const auto shear =
        drive_material_block(block, StrainPathKind::shear, strain_schedule(1e-3, 1e4, 1), 1);
    M += -uni[1].stress[2] / 1e-3 / 3;
    G += shear[1].stress[4] / 1e-3 / 3;
  }
  std::printf("[material block] mean M %+.2f %%, mean G %+.2f %% against the card\n",
              100 * (M / constrained_modulus(el) - 1), 100 * (G / mu - 1));
  EXPECT_NEAR(M / constrained_modulus(el), 1.0, 0.05);
  EXPECT_NEAR(G / mu, 1.0, 0.05);
}

TEST(MaterialBlock, HydroMarbleYieldsBelowTheElasticLineAndUnloadsAlongTheSecant) {
  // Marble's hydro law (lambda_dp = 1, pure damage): beyond u_c1 = 0.03 mm the springs soften,
  // and a damaged spring unloads along its secant, so the block returns to zero stress at zero
  // strain (closed form of Eq. 19 with lambda = 1: f = (1 - D) k delta).
  const Scene s = scene_with("marble", "hydro");
  MaterialBlock block = build_material_block(s, s.bodies[0], kCache, 1, kRelaxCubeCells, 1);
  const auto c = drive_material_block(block, StrainPathKind::uniaxial_strain,
                                      strain_schedule(0.08, 1e4, 40), 1);
  const double M0 = -c[1].stress[2] / c[1].strain; // elastic slope of the first increment
  const double peak = -c[40].stress[2];
  EXPECT_LT(peak, 0.8 * M0 * 0.08); // well below the elastic line (measured 0.5 x)
  EXPECT_GT(c[40].damage, 0.05);
  EXPECT_NEAR(c[80].stress[2] / peak, 0.0, 1e-3);
  for (int k = 41; k < 80; ++k) // unloading stays below the loading branch's peak, positive
    EXPECT_LE(-c[k].stress[2], peak * (1 + 1e-9));
}

// lattice.thresholds = "equalized" (threshold_equalization.hpp): along the hydrostatic path no
// bond of the block with an interior end (those the driver's damage counts) yields before the
// card's strain u_c1 / l_ref (hand value: each direction's compression is e / 3), and at 1.1 x it
// every bond with a measured ratio has, so the block's mean damage is near the closed form of one
// spring at 1.1 u_c1, D = 1 - (1 + 0.1 beta_c1) / 1.1; with "strain" thresholds the same block
// has yielded bonds at 0.95 x (the spread the correction removes).
TEST(EqualizedThresholds, NoBondOfAHydrostaticBlockYieldsBeforeTheCardsStrain) {
  Scene s = scene_with("marble", "hydro");
  const auto damage_at = [&](ThresholdMode mode, double fraction, double* eps_c1 = nullptr) {
    s.lattice.thresholds = mode;
    MaterialBlock block = build_material_block(s, s.bodies[0], kCache, 1, kRelaxCubeCells, 1);
    const double e1 = block.parameters.uc1 * block.parameters.threshold_per_length;
    if (eps_c1) *eps_c1 = e1;
    if (mode == ThresholdMode::equalized) {
      EXPECT_TRUE(block.equalization.has_value());
      EXPECT_LT(block.equalization->max, kMaxFactor); // no bond above the upper bound
    }
    const auto c = drive_material_block(block, StrainPathKind::hydrostatic,
                                        strain_schedule(3 * fraction * e1, 1e4, 1), 1);
    return c[1].damage;
  };
  double eps_c1 = 0;
  EXPECT_EQ(damage_at(ThresholdMode::equalized, 0.95, &eps_c1), 0.0);
  EXPECT_GT(damage_at(ThresholdMode::strain, 0.95), 0.0);
  const double beta = s.bodies[0].material.law_constant("lattice.beta_c1").value_or(0.0);
  const double closed = 1 - (1 + 0.1 * beta) / 1.1;
  const double d = damage_at(ThresholdMode::equalized, 1.1);
  std::printf("[equalized] eps_c1 %.5f, block damage at 1.1 eps_c1 %.4f, one spring %.4f\n", eps_c1,
              d, closed);
  // The bonds outside the bounds (factor 1, r < 1/4) yield later, and after the first yield the
  // shear springs (still elastic) move the field a little: measured within 1 % (README).
  EXPECT_NEAR(d / closed, 1.0, 0.05);
}

} // namespace
} // namespace sb::lattice
