// The elastic-plastic shock impedance match against its limits (no strength: the shock match's
// closed form; acoustic bodies: the elastic match) and against the jump conditions across each
// wave, which the bisection does not use.
#include "workbench/reference/elastic_plastic_match.hpp"
#include "workbench/reference/impedance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb {
namespace {

// Cards: aluminium 6061 and PMMA (cases/materials), G = E / (2 (1 + nu)).
const ElasticPlasticMaterial aluminium{2703, 5350, 1.34, 68.9e9 / 2.66, 276e6};
const ElasticPlasticMaterial pmma{1187, 2600, 1.5, 6.1e9 / 2.66, 120e6};

TEST(ElasticPlasticMatch, WithoutStrengthItIsTheShockImpedanceMatch) {
  ElasticPlasticMaterial a = aluminium, p = pmma;
  a.yield = a.shear_modulus = p.yield = p.shear_modulus = 0;
  const auto ep = elastic_plastic_impact(a, p, 1000);
  const auto closed = shock_impedance_match({a.rho0, a.C0, a.s}, {p.rho0, p.C0, p.s}, 1000);
  // Bisection to 1e-15 relative on the particle velocity; the rest follows from it.
  EXPECT_NEAR(ep.contact_velocity / closed.up, 1.0, 1e-9);
  EXPECT_NEAR(ep.target.stress / closed.stress, 1.0, 1e-9);
  EXPECT_FALSE(ep.target.two_waves);
  // The Lagrangian speed of a shock into material at rest is Us itself (eta = up / Us).
  EXPECT_NEAR(ep.target.shock_speed / closed.Us, 1.0, 1e-9);
}

TEST(ElasticPlasticMatch, AcousticBodiesGiveTheElasticMatch) {
  const ElasticPlasticMaterial a{2703, 6000, 0, 0, 0}, b{1187, 2760, 0, 0, 0};
  const auto ep = elastic_plastic_impact(a, b, 385);
  const auto el = elastic_impact(2703 * 6000.0, 1187 * 2760.0, 385);
  EXPECT_NEAR(ep.target.stress / el.stress, 1.0, 1e-9);
  EXPECT_NEAR(ep.contact_velocity / el.particle_velocity, 1.0, 1e-9);
}

// Jump conditions of a two-wave state: sigma_Y = rho0 U_e u_Y, u_Y = U_e eta_Y (precursor);
// d_sigma = rho0 U_p d_u, d_u = U_p d_eta (plastic shock); the yielded state is P_H + 2/3 Y.
void expect_jump_conditions(const ElasticPlasticMaterial& m, const TwoWaveState& w) {
  const double eta_y = w.two_waves ? m.eta_yield() : 0.0;
  const double s_y = w.two_waves ? w.precursor_stress : 0.0;
  const double u_y = eta_y * w.precursor_speed;
  if (w.two_waves) EXPECT_NEAR(w.precursor_stress / (m.rho0 * w.precursor_speed * u_y), 1.0, 1e-12);
  EXPECT_NEAR((w.stress - s_y) / (m.rho0 * w.shock_speed * (w.u - u_y)), 1.0, 1e-9);
  EXPECT_NEAR((w.u - u_y) / (w.shock_speed * (w.eta - eta_y)), 1.0, 1e-9);
  EXPECT_NEAR(w.stress - m.hugoniot_pressure(w.eta), 2.0 / 3.0 * m.yield, 1e-6);
}

TEST(ElasticPlasticMatch, AluminiumOnPmmaSatisfiesTheJumpConditionsOfEveryWave) {
  // Hand values of the PMMA precursor: eta_Y = Y / 2G = 120e6 / (2 x 2.2932e9) = 0.026164;
  // sigma_Y = P_H(eta_Y) + 4/3 G eta_Y = 0.22742 + 0.08000 = 0.30742 GPa.
  const auto slow = elastic_plastic_impact(aluminium, pmma, 200);
  ASSERT_TRUE(slow.target.two_waves); // U_p 2.9 km/s behind U_e 3.1 km/s
  EXPECT_NEAR(slow.target.precursor_stress, 0.30742e9, 0.00005e9);
  expect_jump_conditions(pmma, slow.target);

  // At 1000 m/s the PMMA's plastic shock (3.9 km/s) outruns its precursor (3.1 km/s): one shock;
  // the aluminium flyer (G = 25.9 GPa) still carries two waves back.
  const auto ep = elastic_plastic_impact(aluminium, pmma, 1000);
  EXPECT_FALSE(ep.target.two_waves);
  EXPECT_GT(ep.target.shock_speed, slow.target.precursor_speed);
  ASSERT_TRUE(ep.flyer.two_waves);
  expect_jump_conditions(pmma, ep.target);
  expect_jump_conditions(aluminium, ep.flyer);
  // The contact: equal stress on both sides, velocities adding up to the impact's.
  EXPECT_NEAR(ep.flyer.stress / ep.target.stress, 1.0, 1e-9);
  EXPECT_NEAR(ep.flyer.u + ep.target.u, 1000.0, 1e-6);
  // Above the strengthless match (3.4548 GPa, the LASL Hugoniots alone) by less than 2/3 of the
  // two yields, far above the elastic match (2.736 GPa).
  EXPECT_GT(ep.target.stress, 3.4548e9);
  EXPECT_LT(ep.target.stress, 3.4548e9 + 2.0 / 3.0 * (pmma.yield + aluminium.yield));
}

} // namespace
} // namespace sb
