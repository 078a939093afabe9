// Elastic and shock impedance matching against hand values (issue 2, item 6; DESIGN.md
// "Analytic references").
#include "workbench/base/error.hpp"
#include "workbench/input/material.hpp"
#include "workbench/reference/impedance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// Table 1 of the seed paper.
const sb::ElasticSet marble_quasi_static{40.0e9, 0.20};
const sb::ElasticSet marble_dynamic{55.1e9, 0.31};
const sb::ElasticSet copper{130.8e9, 0.31};
const sb::ElasticSet pmma{6.1e9, 0.33};
constexpr double rho_marble = 2680, rho_copper = 8930, rho_pmma = 1187;

double impedance(const sb::ElasticSet& e, double rho) {
  return sb::acoustic_impedance(rho, sb::longitudinal_wave_speed(e, rho));
}

TEST(Impedance, LongitudinalWaveSpeedsMatchDesignValues) {
  // Hand: M = E(1-nu)/((1+nu)(1-2nu)); marble qs: 40e9*0.8/(1.2*0.6) = 44.44 GPa,
  // sqrt(44.44e9/2680) = 4072.3 m/s. DESIGN.md quotes whole m/s, hence +-0.5 m/s.
  EXPECT_NEAR(sb::longitudinal_wave_speed(marble_quasi_static, rho_marble), 4072.0, 0.5);
  EXPECT_NEAR(sb::longitudinal_wave_speed(marble_dynamic, rho_marble), 5338.0, 0.5);
  EXPECT_NEAR(sb::longitudinal_wave_speed(copper, rho_copper), 4506.0, 0.5);
  EXPECT_NEAR(sb::longitudinal_wave_speed(pmma, rho_pmma), 2759.0, 0.5);
}

TEST(Impedance, CopperOnQuasiStaticMarbleAt385) {
  // Hand: Z_Cu = 8930 * 4505.8 = 40.238e6, Z_m = 2680 * 4072.3 = 10.914e6 Pa s/m;
  // sigma = 385 * Z_Cu Z_m / (Z_Cu + Z_m) = 3.3053 GPa; u* = 385 * Z_Cu/(Z_Cu+Z_m) = 302.85 m/s.
  const double z_cu = impedance(copper, rho_copper),
               z_m = impedance(marble_quasi_static, rho_marble);
  const sb::ElasticImpact hit = sb::elastic_impact(z_cu, z_m, 385.0);
  EXPECT_NEAR(hit.stress, 3.3053e9, 1e-4 * 3.3053e9); // 5 digits of the hand value
  EXPECT_NEAR(hit.particle_velocity, 302.85, 0.01);
  // The "3.30 GPa" is the same number to two decimals (truncated, not rounded).
  EXPECT_NEAR(hit.stress, 3.30e9, 0.01e9);
  // Momentum balance of the two shocked columns: flyer loses Z_Cu (v - u*), target gains Z_m u*.
  EXPECT_NEAR(z_cu * (385.0 - hit.particle_velocity), hit.stress, 1e-9 * hit.stress);
}

TEST(Impedance, TransmissionIntoPmma) {
  // Hand: Z_p = 1187 * 2759.4 = 3.2754e6; T = 2 Z_p/(Z_m + Z_p) = 0.46167;
  // 3.3053 GPa * 0.46167 = 1.5260 GPa (the 1.53 GPa).
  const double z_cu = impedance(copper, rho_copper),
               z_m = impedance(marble_quasi_static, rho_marble);
  const double z_p = impedance(pmma, rho_pmma);
  const double t = sb::stress_transmission_coefficient(z_m, z_p);
  EXPECT_NEAR(t, 0.46167, 1e-5);
  EXPECT_NEAR(sb::stress_reflection_coefficient(z_m, z_p), -0.53833, 1e-5);
  const double transmitted = t * sb::elastic_impact(z_cu, z_m, 385.0).stress;
  EXPECT_NEAR(transmitted, 1.5260e9, 1e-4 * 1.526e9);
  EXPECT_NEAR(transmitted, 1.53e9, 0.005e9);
}

TEST(Impedance, CoefficientsConserveStressAndEnergyFlux) {
  // Stress continuity: 1 + R = T. Energy flux (sigma^2 / Z per unit area and time):
  // 1 = R^2 + T^2 Z_from / Z_into. Free surface: R = -1, T = 0. Rounding only: 1e-14.
  for (double z1 : {1e6, 10.9e6, 40.2e6})
    for (double z2 : {3.3e6, 10.9e6, 55e6}) {
      const double t = sb::stress_transmission_coefficient(z1, z2);
      const double r = sb::stress_reflection_coefficient(z1, z2);
      EXPECT_NEAR(1.0 + r, t, 1e-14);
      EXPECT_NEAR(r * r + t * t * z1 / z2, 1.0, 1e-14);
    }
  EXPECT_EQ(sb::stress_reflection_coefficient(10e6, 0.0), -1.0);
  EXPECT_EQ(sb::stress_transmission_coefficient(10e6, 0.0), 0.0);
}

TEST(Impedance, ShockMatchReducesToElasticWhenSlopeIsZero) {
  // s = 0, C0 = c_L: rho1 c1 (v - u) = rho2 c2 u, i.e. the elastic match; rounding only.
  const double c_cu = sb::longitudinal_wave_speed(copper, rho_copper);
  const double c_m = sb::longitudinal_wave_speed(marble_quasi_static, rho_marble);
  const sb::ShockMatch m = sb::shock_impedance_match(sb::elastic_hugoniot(rho_copper, c_cu),
                                                     sb::elastic_hugoniot(rho_marble, c_m), 385.0);
  const sb::ElasticImpact e = sb::elastic_impact(rho_copper * c_cu, rho_marble * c_m, 385.0);
  EXPECT_NEAR(m.up, e.particle_velocity, 1e-12 * 385.0);
  EXPECT_NEAR(m.stress, e.stress, 1e-12 * e.stress);
  EXPECT_DOUBLE_EQ(m.Us, c_m);
  EXPECT_DOUBLE_EQ(m.Us_back, c_cu);
}

// LASL values of DESIGN.md.
const sb::LinearHugoniot copper_lasl{8930, 3940, 1.49};
const sb::LinearHugoniot pmma_lasl{1186, 2600, 1.5};

TEST(Impedance, ShockMatchCopperOnPmmaHandValue) {
  // Hand iteration of 8930 (3940 + 1.49 (385-u)) (385-u) = 1186 (2600 + 1.5 u) u:
  // u = 349 -> LHS 1.2839 GPa < RHS 1.2929 GPa; u = 348.8 -> 1.2911 vs 1.2920; linear
  // interpolation u = 348.78 m/s, Us = 2600 + 1.5 u = 3123.2 m/s, sigma = 1.2919 GPa.
  const sb::ShockMatch m = sb::shock_impedance_match(copper_lasl, pmma_lasl, 385.0);
  EXPECT_NEAR(m.up, 348.78, 0.01);
  EXPECT_NEAR(m.Us, 3123.2, 0.05);
  EXPECT_NEAR(m.stress, 1.2919e9, 1e-4 * 1.2919e9);
  EXPECT_NEAR(m.Us_back, 3940 + 1.49 * (385.0 - m.up), 1e-9);

  // Second method: bisection on the stress mismatch, to 1e-12 m/s.
  auto mismatch = [](double u) { return copper_lasl.stress(385.0 - u) - pmma_lasl.stress(u); };
  double lo = 0, hi = 385.0;
  for (int i = 0; i < 200; ++i)
    (mismatch(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(m.up, 0.5 * (lo + hi), 1e-9);
  // Equal stress on both sides of the contact (rounding of ~1e9-sized terms).
  EXPECT_NEAR(copper_lasl.stress(385.0 - m.up), m.stress, 1e-9 * m.stress);
}

TEST(Impedance, ShockMatchSymmetricImpactWhereQuadraticTermVanishes) {
  // rho1 s1 = rho2 s2 (same material) makes the u^2 coefficient zero; symmetry gives u = v/2.
  const sb::ShockMatch m = sb::shock_impedance_match(copper_lasl, copper_lasl, 385.0);
  EXPECT_NEAR(m.up, 192.5, 1e-10);
  EXPECT_NEAR(m.Us, 3940 + 1.49 * 192.5, 1e-9);
  EXPECT_NEAR(m.stress, 8930 * (3940 + 1.49 * 192.5) * 192.5, 1e-6);
  // Nearly vanishing coefficient: continuous (no special-case jump) -- compare with bisection.
  const sb::LinearHugoniot nearly{8930 * (1 + 1e-13), 3940, 1.49};
  EXPECT_NEAR(sb::shock_impedance_match(copper_lasl, nearly, 385.0).up, 192.5, 1e-6);
}

TEST(Impedance, ShockTransmissionMirroredHugoniot) {
  // s = 0: the mirrored-Hugoniot transmission equals the elastic coefficient T (rounding only).
  const sb::LinearHugoniot m_el{2680, 4072.3, 0}, p_el{1187, 2759.4, 0};
  const double up_a = 302.85, sigma_a = 2680 * 4072.3 * up_a;
  const sb::ShockMatch t = sb::transmit_shock(m_el, p_el, up_a);
  const double coefficient = sb::stress_transmission_coefficient(2680 * 4072.3, 1187 * 2759.4);
  EXPECT_NEAR(t.stress, coefficient * sigma_a, 1e-12 * sigma_a);
  // Into the same material nothing changes: u = up_A exactly by symmetry of the mirror.
  const sb::ShockMatch same = sb::transmit_shock(copper_lasl, copper_lasl, 100.0);
  EXPECT_NEAR(same.up, 100.0, 1e-10);
  EXPECT_NEAR(same.stress, copper_lasl.stress(100.0), 1e-6);
  // Into a softer material: release, higher particle velocity, lower stress; the state lies on
  // both the target Hugoniot and the mirrored source Hugoniot.
  const sb::ShockMatch soft = sb::transmit_shock(copper_lasl, pmma_lasl, 100.0);
  EXPECT_GT(soft.up, 100.0);
  EXPECT_LT(soft.stress, copper_lasl.stress(100.0));
  EXPECT_NEAR(soft.stress, copper_lasl.stress(200.0 - soft.up), 1e-9 * soft.stress);
}

TEST(Impedance, BadInputIsRefused) {
  EXPECT_THROW(sb::elastic_impact(40e6, 10e6, -385.0), sb::InputError);
  EXPECT_THROW(sb::acoustic_impedance(-1.0, 4000.0), sb::InputError);
  EXPECT_THROW(sb::shock_impedance_match({0, 3940, 1.49}, pmma_lasl, 385.0), sb::InputError);
  EXPECT_THROW(sb::stress_reflection_coefficient(0.0, 1e6), sb::InputError);
}

} // namespace
