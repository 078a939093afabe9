// The continuum half of `shockbench material` against closed forms: Hooke in uniaxial strain,
// the EOS's Hugoniot plus the J2 offset 2/3 Y after yield, and the brittle counterpart's break.
#include "continuum/law_eos_j2.hpp"
#include "continuum/material_point.hpp"
#include "continuum/spring_bundle.hpp"
#include "workbench/input/material.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::continuum {
namespace {

sb::Body body(const std::string& material, const std::string& law) {
  sb::Body b;
  b.name = "specimen";
  b.material = sb::read_material_card(std::filesystem::path(SB_SOURCE_DIR) / "cases" / "materials" /
                                      (material + ".toml"));
  b.elastic_set = b.material.default_elastic_set;
  b.elastic = b.material.elastic_set(b.elastic_set);
  b.continuum_law = law;
  return b;
}

TEST(MaterialPoint, ElasticUniaxialStrainIsSigmaEqualsMEpsOnBothLegs) {
  const sb::Body b = body("marble", "elastic");
  const Lame l = Lame::from(b.elastic.E, b.elastic.nu);
  const auto c =
      drive_material_point(b, {}, StrainPathKind::uniaxial_strain, strain_schedule(0.01, 1e4, 20));
  ASSERT_EQ(c.size(), 41u);
  for (const auto& s : c) {
    // Round-off only: Hooke's law is what the point evaluates.
    EXPECT_NEAR(-s.stress[2], l.constrained() * s.strain, 1e-9 * l.constrained() * 0.01);
    EXPECT_NEAR(-s.stress[0], l.lambda * s.strain, 1e-9 * l.constrained() * 0.01);
  }
  EXPECT_NEAR(c.back().stress[2], 0.0, 1e-6);
}

TEST(MaterialPoint, EosJ2FollowsTheHugoniotPlusTwoThirdsOfTheYield) {
  // Copper compressed slowly to eta = 5 %: the pressure follows the isentrope, within O(eta^3)
  // of the Hugoniot (0.3 % here at Gamma0 = 2, measured against the closed form), and the
  // longitudinal stress exceeds the pressure by the J2 offset 2/3 Y once yielded.
  const sb::Body b = body("copper", "eos_j2");
  const auto c =
      drive_material_point(b, {}, StrainPathKind::uniaxial_strain, strain_schedule(0.05, 1e4, 400));
  const auto& peak = c[400];
  ASSERT_NEAR(peak.strain, 0.05, 1e-12);
  const double eta = 0.05; // J = 1 - e exactly in uniaxial strain
  const double PH =
      hugoniot_pressure(b.material.density, b.material.eos->C0, b.material.eos->s, eta);
  EXPECT_NEAR(pressure(peak.stress) / PH, 1.0, 0.005);
  const double Y = *b.material.strength.yield;
  EXPECT_NEAR((-peak.stress[2] - pressure(peak.stress)) / (2.0 / 3.0 * Y), 1.0, 1e-6);
  EXPECT_NEAR(equivalent_shear_stress(peak.stress) / Y, 1.0, 1e-6);
}

TEST(MaterialPoint, BrittleBundleBreaksEachDirectionAtTheTensileStrain) {
  sb::Body b = body("marble", "brittle");
  b.material.law_constants.erase("lattice.un_star"); // from strength.tensile / E
  b.material.law_constants.erase("lattice.us_star");
  b.material.strength.shear = 1e9; // far away: only the tensile breaks
  const double eps_t = *b.material.strength.tensile / b.elastic.E;
  // Pure shear eps_xz = gamma / 2: direction n has eps_n = gamma n_x n_z, largest (gamma / 2) at
  // 45 degrees, where the rule has directions: the first break is at gamma = 2 eps_t, and at
  // gamma = 4 eps_t every direction with n_x n_z >= 1/4 has broken.
  const auto c =
      drive_material_point(b, {}, StrainPathKind::shear, strain_schedule(4 * eps_t, 1e4, 100));
  const Lame l = Lame::from(b.elastic.E, b.elastic.nu);
  double broken_weight = 0;
  for (int k = 0; k < kBundleDirections; ++k) {
    const auto& n = SpringBundle::directions()[k];
    if (n[0] * n[2] >= 0.25 * (1 - 1e-12)) broken_weight += SpringBundle::weights()[k];
  }
  ASSERT_GT(broken_weight, 0.0);
  for (std::size_t k = 0; k <= 100; ++k) {
    const auto& s = c[k];
    if (s.strain < 2 * eps_t * (1 - 1e-9)) { // intact: Hooke
      EXPECT_EQ(s.damage, 0.0);
      EXPECT_NEAR(s.stress[4], l.mu * s.strain, 1e-9 * l.mu * eps_t);
    }
    if (s.strain > 2 * eps_t * (1 + 1e-9)) // broken directions carry no tension: below Hooke
      EXPECT_LT(s.stress[4], l.mu * s.strain * (1 - 1e-6)) << s.strain;
  }
  EXPECT_NEAR(c[100].damage, broken_weight, 1e-12);
  EXPECT_NEAR(c[200].stress[4], 0.0, 1e-9 * l.mu * eps_t); // unloaded: nothing left strained
  EXPECT_NEAR(c[200].damage, broken_weight, 1e-12);        // no healing
}

} // namespace
} // namespace sb::continuum
