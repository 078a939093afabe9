// Force-deformation paths of each bond law against the seed's equations, point by point
// (Eq. 2 and 4 brittle; Eq. 10-19 tri-linear hydro-compressive with damage-plastic coupling;
// Eq. 20-22 rate dependence). The expected values are computed here by hand from the equations.
#include "lattice/law_brittle.hpp"
#include "lattice/law_elastic.hpp"
#include "lattice/law_hydro.hpp"
#include "lattice/law_hydro_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::lattice {
namespace {

constexpr double k = 2e7; // N/m
constexpr double tight = 1e-9;

BondDeformation at(double delta, double shear = 0.0, double t = 0.0, double dt = 1e-9) {
  BondDeformation d;
  d.delta = delta;
  d.shear2 = shear * shear;
  d.kn = k;
  d.ks = 0.5 * k;
  d.time = t;
  d.dt = dt;
  return d;
}

TEST(BrittleLaw, BreaksInTensionAndBecomesACompressionOnlyContact) {
  LawParameters p;
  p.un_star = 1e-6;
  p.us_star = 2e-6;
  BrittleLaw::State st;
  EXPECT_NEAR(BrittleLaw::respond(p, st, at(0.5e-6)).fn, k * 0.5e-6, tight);
  EXPECT_EQ(BrittleLaw::respond(p, st, at(0.9e-6)).shear_factor, 1.0);
  // Eq. 2: at u_n* the spring breaks; the stored energy 1/2 k u^2 + 1/2 k_s s^2 is dissipated.
  const SpringResponse br = BrittleLaw::respond(p, st, at(1.0e-6, 1e-7));
  EXPECT_EQ(br.fn, 0.0);
  EXPECT_EQ(br.shear_factor, 0.0);
  EXPECT_NEAR(br.dissipated, 0.5 * k * 1e-12 + 0.25 * k * 1e-14, 1e-15);
  EXPECT_EQ(BrittleLaw::respond(p, st, at(0.3e-6)).fn, 0.0); // no tension any more
  EXPECT_NEAR(BrittleLaw::respond(p, st, at(-0.4e-6)).fn, -k * 0.4e-6, tight); // contact
  EXPECT_EQ(BrittleLaw::damage(st), 1.0);
}

TEST(BrittleLaw, BreaksInShear) {
  LawParameters p;
  p.us_star = 2e-6;
  BrittleLaw::State st;
  EXPECT_EQ(BrittleLaw::respond(p, st, at(0, 1.9e-6)).shear_factor, 1.0);
  EXPECT_EQ(BrittleLaw::respond(p, st, at(-1e-6, 2.0e-6)).shear_factor, 0.0); // Eq. 4
  EXPECT_NEAR(BrittleLaw::respond(p, st, at(-1e-6)).fn, -k * 1e-6, tight);    // still a contact
}

// Eq. 10 envelope for u_c1 = 1, u_c2 = 3 (um), beta_c1 = 0.25, beta_c2 = 0.
TEST(HydroLaw, EnvelopeIsTheTriLinearEq10) {
  const double u1 = 1e-6, u2 = 3e-6, b1 = 0.25, b2 = 0.0;
  EXPECT_NEAR(hydro_envelope(0.5e-6, k, u1, u2, b1, b2), k * 0.5e-6, tight);
  EXPECT_NEAR(hydro_envelope(2e-6, k, u1, u2, b1, b2), k * (1e-6 + 0.25e-6), tight);
  EXPECT_NEAR(hydro_envelope(5e-6, k, u1, u2, b1, b2), k * (1e-6 + 0.5e-6), tight);
  // Softening never pushes the force through zero.
  EXPECT_EQ(hydro_envelope(10e-6, k, u1, u2, -1.0, -1.0), 0.0);
}

LawParameters hydro(double lambda) {
  LawParameters p;
  p.uc1 = 1e-6;
  p.uc2 = 3e-6;
  p.beta_c1 = 0.25;
  p.beta_c2 = 0.0;
  p.lambda_dp = lambda;
  return p;
}

// Load to c = 2 um (envelope: F = k (1 + 0.25) um = 1.25 k um), unload to c = 1 um, reload to
// 2.5 um. Hand values from Eq. 12-19 at c_max = 2 um: S = 1.25 / 2 = 0.625, D* = 0.375,
// u_p* = 2 - 1.25 = 0.75 um.
TEST(HydroLaw, PureDamageUnloadsAlongTheSecant) {
  const LawParameters p = hydro(1.0);
  HydroHistory h;
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-0.5e-6)).fn, -k * 0.5e-6, tight); // elastic
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-2e-6)).fn, -k * 1.25e-6, tight);  // envelope
  EXPECT_NEAR(h.damage, 0.375, 1e-12);
  // Eq. 15: F = (1 - D*) k u on unloading.
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-1e-6)).fn, -(1 - 0.375) * k * 1e-6, tight);
  EXPECT_NEAR(HydroLaw::respond(p, h, at(0.5e-6)).fn, (1 - 0.375) * k * 0.5e-6, tight);
  // Reload past c_max joins the envelope again: F(2.5 um) = k (1 + 0.25 x 1.5) um.
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-2.5e-6)).fn, -k * 1.375e-6, tight);
}

TEST(HydroLaw, PurePlasticUnloadsWithTheElasticSlope) {
  const LawParameters p = hydro(0.0);
  HydroHistory h;
  HydroLaw::respond(p, h, at(-2e-6));
  EXPECT_NEAR(h.plastic, 0.75e-6, 1e-18);
  // Eq. 18: F = (u - u_p*) k, i.e. a compressive force k (c - u_p*) until c = u_p*.
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-1e-6)).fn, -k * (1e-6 - 0.75e-6), tight);
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-0.75e-6)).fn, 0.0, tight);
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-0.5e-6)).fn, k * 0.25e-6, tight); // shifted origin
}

TEST(HydroLaw, CoupledDamagePlasticMixesBothByLambda) {
  const LawParameters p = hydro(0.4);
  HydroHistory h;
  HydroLaw::respond(p, h, at(-2e-6));
  // Eq. 19 at c = 1 um after c_max = 2 um.
  const double expected = 0.6 * k * (-1e-6 + 0.75e-6) + 0.4 * (1 - 0.375) * k * (-1e-6);
  EXPECT_NEAR(HydroLaw::respond(p, h, at(-1e-6)).fn, expected, tight);
}

// A closed loop 0 -> c_max -> 0 dissipates the area between the envelope and the unloading
// path: damage: int_0^cmax F dc - 1/2 (1 - D*) k cmax^2 (the secant triangle).
TEST(HydroLaw, DissipationOfALoopIsTheEnclosedArea) {
  const LawParameters p = hydro(1.0);
  HydroHistory h;
  double dissipated = 0;
  const int n = 20000;
  for (int i = 1; i <= n; ++i)
    dissipated += HydroLaw::respond(p, h, at(-2e-6 * i / n)).dissipated;
  for (int i = n - 1; i >= 0; --i)
    dissipated += HydroLaw::respond(p, h, at(-2e-6 * i / n)).dissipated;
  const double area =
      0.5 * k * 1e-12 + k * (1e-6 * 1e-6 + 0.5 * 0.25 * 1e-12) - 0.5 * (1 - 0.375) * k * 4e-12;
  EXPECT_NEAR(dissipated / area, 1.0, 1e-3); // trapezoidal work over 2 x 20000 steps
}

// Eq. 20-22: constant-rate compression c = r t passes 0.99 u_c1 at t0 = 0.99 u_c1 / r, so the
// average rate is r exactly, and the first yield moves to u_c1 alpha r / v_ref when
// alpha r > v_ref. Two rates: one below the threshold (static yield), one above.
// (per_length, length: lattice.thresholds = "strain" with 1 / l_mean, and the bond's length.)
double yield_point(double rate, double per_length = 0.0, double length = 1e-3) {
  LawParameters p = hydro(1.0);
  p.beta_c1 = 0.0; // flat after yield: the yield is where the force stops growing
  p.uc2 = 1.0;
  p.v_ref = 0.255;
  p.rate_alpha = 0.43;
  p.threshold_per_length = per_length;
  HydroRateHistory h;
  const double dt = 1e-11;
  double last = 0;
  for (int i = 1; i < 2000000; ++i) {
    const double t = i * dt, c = rate * t;
    BondDeformation d = at(-c, 0.0, t, dt);
    d.length = length;
    const double f = -HydroRateLaw::respond(p, h, d).fn;
    if (f < k * c * (1 - 1e-9)) return last; // left the elastic line at the previous step
    last = c;
  }
  return last;
}

TEST(HydroRateLaw, YieldMovesWithTheAverageRateAsEq21Predicts) {
  const double uc1 = 1e-6, v_ref = 0.255, alpha = 0.43;
  const double slow = 0.3; // alpha r = 0.129 < v_ref: static yield
  EXPECT_NEAR(yield_point(slow) / uc1, 1.0, 1e-3);
  const double fast = 3.0; // alpha r = 1.29 > v_ref
  EXPECT_NEAR(yield_point(fast) / (uc1 * alpha * fast / v_ref), 1.0, 1e-3);
  EXPECT_NEAR(rate_factor(fast, v_ref, alpha), alpha * fast / v_ref, 1e-12);
  EXPECT_EQ(rate_factor(slow, v_ref, alpha), 1.0);
}

// Eq. 20's clock starts when the compression passes 0.99 x the bond's own u_c1 (its
// threshold_scale and normal_factor included: here 1.6 x 1.25 = 2). A load slow up to 1.5 u_c1 and
// fast after it puts that trigger, 1.98 u_c1, in the fast part, so the average rate is the fast
// rate alone and the yield is Eq. 21's for it, 2 u_c1 alpha r_fast / (2 v_ref) (10.1 u_c1). A
// clock started at the card's unscaled 0.99 u_c1 would average in the slow part (about 0.5 m/s
// against 6), stay below v_ref x 2 and yield statically at 2 u_c1: a constant-rate load cannot
// tell the two apart, this one can.
TEST(HydroRateLaw, TheRateClockStartsAtTheBondsOwnScaledYield) {
  LawParameters p = hydro(1.0);
  p.beta_c1 = 0.0; // flat after yield: the yield is where the force stops growing
  p.uc2 = 1.0;
  p.v_ref = 0.255;
  p.rate_alpha = 0.43;
  p.threshold_per_length = 1.0 / 1e-3;
  const double uc1 = 1e-6, slow = 0.03, fast = 6.0, c_switch = 1.5 * uc1;
  const double t_switch = c_switch / slow;
  HydroRateHistory h;
  double last = 0, t = 0;
  for (long i = 1; i < 3000000; ++i) {
    const double dt = t < t_switch ? 1e-9 : 1e-11; // 0.03 / 0.06 nm of compression per step
    t += dt;
    const double c = t <= t_switch ? slow * t : c_switch + fast * (t - t_switch);
    BondDeformation d = at(-c, 0.0, t, dt);
    d.length = 1.6e-3;
    d.normal_factor = 1.25;
    if (-HydroRateLaw::respond(p, h, d).fn < k * c * (1 - 1e-9)) break;
    last = c;
  }
  EXPECT_NEAR(last / (2 * uc1 * p.rate_alpha * fast / (2 * p.v_ref)), 1.0, 1e-3);
}

// lattice.thresholds = "strain": a bond of length l carries every threshold times l / l_mean, so
// a bond twice the mean length yields and breaks at twice the deformation, and the rate law's
// factor depends on the strain rate (a bond twice as long, loaded twice as fast, has the same
// factor); with the seed's displacement thresholds the length plays no part.
TEST(StrainThresholds, ABondTwiceTheMeanLengthYieldsAndBreaksAtTwiceTheDeformation) {
  const double l_mean = 1e-3, per_length = 1.0 / l_mean, uc1 = 1e-6, v_ref = 0.255, alpha = 0.43;
  const auto bond = [&](double delta, double length) {
    BondDeformation d = at(delta);
    d.length = length;
    return d;
  };
  LawParameters p;
  p.un_star = 1e-6;
  p.threshold_per_length = per_length;
  BrittleLaw::State a, b;
  EXPECT_EQ(BrittleLaw::respond(p, a, bond(1.9e-6, 2 * l_mean)).shear_factor, 1.0);
  EXPECT_EQ(BrittleLaw::respond(p, a, bond(2.0e-6, 2 * l_mean)).shear_factor, 0.0);
  EXPECT_EQ(BrittleLaw::respond(p, b, bond(1.0e-6, l_mean)).shear_factor, 0.0);
  // The shear break too: u_s* = 1 um on the long bond breaks at |s| = 2 um, not before.
  p.us_star = 1e-6;
  BondDeformation sheared = bond(0.0, 2 * l_mean);
  sheared.shear2 = 1.9e-6 * 1.9e-6;
  EXPECT_FALSE(bond_breaks(p, sheared));
  sheared.shear2 = 2.0e-6 * 2.0e-6;
  EXPECT_TRUE(bond_breaks(p, sheared));
  LawParameters h = hydro(1.0);
  h.threshold_per_length = per_length;
  HydroHistory s;
  // Below 2 u_c1 the long bond is elastic; at 4 u_c1 it is on the envelope of 2 u_c1, 2 u_c2.
  EXPECT_NEAR(HydroLaw::respond(h, s, bond(-1.9e-6, 2 * l_mean)).fn, -k * 1.9e-6, tight);
  EXPECT_NEAR(HydroLaw::respond(h, s, bond(-4e-6, 2 * l_mean)).fn,
              -hydro_envelope(4e-6, k, 2 * h.uc1, 2 * h.uc2, h.beta_c1, h.beta_c2), tight);
  // Rate law: static and dynamic yield twice as far on the long bond loaded twice as fast.
  const double slow = 0.3, fast = 3.0;
  EXPECT_NEAR(yield_point(2 * slow, per_length, 2 * l_mean) / (2 * uc1), 1.0, 1e-3);
  EXPECT_NEAR(yield_point(2 * fast, per_length, 2 * l_mean) / (2 * uc1 * alpha * fast / v_ref), 1.0,
              1e-3);
  // Displacement thresholds (the default): the same yield whatever the length.
  EXPECT_NEAR(yield_point(fast, 0.0, 2 * l_mean) / (uc1 * alpha * fast / v_ref), 1.0, 1e-3);
  EXPECT_EQ(threshold_scale(LawParameters{}, 2 * l_mean), 1.0);
}

// lattice.thresholds = "equalized": on top of the strain mode's l / l_ref (here 2: a bond of twice
// the reference length), a bond's normal_factor multiplies its normal thresholds (u_c1, u_c2,
// u_n*, and the rate law's v_ref) and leaves u_s* alone: a bond of factor 1.5 yields and breaks in
// tension at 2 x 1.5 = 3 x the card's deformation and in shear at 2 x (hand values against the
// envelope of the scaled thresholds; the break checks 1 % either side of the threshold).
TEST(EqualizedThresholds, TheNormalFactorScalesTheNormalThresholdsAndNotTheShearBreak) {
  const double factor = 1.5, l_ref = 1e-3, length = 2e-3, uc1 = 1e-6;
  const auto bond = [&](double delta) {
    BondDeformation d = at(delta);
    d.length = length;
    d.normal_factor = factor;
    return d;
  };
  LawParameters p;
  p.un_star = 1e-6;
  p.us_star = 1e-6;
  p.threshold_per_length = 1.0 / l_ref;
  BrittleLaw::State a;
  EXPECT_EQ(BrittleLaw::respond(p, a, bond(2.97e-6)).shear_factor, 1.0);
  EXPECT_EQ(BrittleLaw::respond(p, a, bond(3.03e-6)).shear_factor, 0.0);
  BondDeformation sheared = bond(0.0);
  sheared.shear2 = 1.98e-6 * 1.98e-6;
  EXPECT_FALSE(bond_breaks(p, sheared));
  sheared.shear2 = 2.02e-6 * 2.02e-6; // u_s* x 2, not x 3
  EXPECT_TRUE(bond_breaks(p, sheared));
  LawParameters h = hydro(1.0);
  h.threshold_per_length = 1.0 / l_ref;
  HydroHistory s;
  EXPECT_NEAR(HydroLaw::respond(h, s, bond(-2.97 * uc1)).fn, -k * 2.97 * uc1, tight);
  EXPECT_NEAR(HydroLaw::respond(h, s, bond(-12e-6)).fn,
              -hydro_envelope(12e-6, k, 3 * h.uc1, 3 * h.uc2, h.beta_c1, h.beta_c2),
              1e-9 * k * 12e-6);
  // Rate law: v_ref scales by 3 too, so the bond loaded 3 x as fast as a unit bond has the unit
  // bond's rate factor, on 3 x its static yield.
  LawParameters r = hydro(1.0);
  r.beta_c1 = 0.0;
  r.uc2 = 1.0;
  r.v_ref = 0.255;
  r.rate_alpha = 0.43;
  r.threshold_per_length = 1.0 / l_ref;
  const double rate = 3.0, dt = 1e-11;
  HydroRateHistory hr;
  double last = 0;
  for (int i = 1; i < 2000000; ++i) {
    const double t = i * dt, c = 3 * rate * t;
    BondDeformation d = at(-c, 0.0, t, dt);
    d.length = length;
    d.normal_factor = factor;
    if (-HydroRateLaw::respond(r, hr, d).fn < k * c * (1 - 1e-9)) break;
    last = c;
  }
  EXPECT_NEAR(last / (3 * uc1 * r.rate_alpha * rate / r.v_ref), 1.0, 1e-3);
}

// The Hugoniot stiffening is elastic: a bond of length l = 1 mm loaded to 12 % compression and back
// carries f = Eq. 19 - k l G(c / l) (G from workbench/physics/hugoniot_stiffening.hpp), stores
// k l^2 int G on top of the spring's energy, and dissipates exactly what the seed's spring alone
// dissipates over the same cycle (the work balance of hydro_update counts the stiffening's work
// against its stored energy).
TEST(HydroLaw, HugoniotStiffeningIsElasticAndDissipatesNothing) {
  const double l = 1e-3;
  LawParameters plain;
  plain.uc1 = 0.03e-3;
  plain.uc2 = 0.1e-3;
  plain.beta_c1 = 0.1;
  plain.lambda_dp = 0.5;
  LawParameters stiff = plain;
  stiff.stiffening = std::make_shared<const HugoniotStiffening>(
      LinearHugoniot{2680.0, 2620.0, 3.319}, BundleConstants::from_young(40e9, 0.2),
      TriLinearStrains{0.03, 0.1, 0.1, 0.0}, 12e9, "test");
  HydroLaw::State a, b;
  double dissipated_plain = 0, dissipated_stiff = 0;
  const int n = 4000;
  for (int i = 0; i <= 2 * n; ++i) {
    const double c = 0.12e-3 * (i <= n ? double(i) / n : double(2 * n - i) / n);
    BondDeformation d = at(-c);
    d.length = l;
    const SpringResponse rp = HydroLaw::respond(plain, a, d), rs = HydroLaw::respond(stiff, b, d);
    dissipated_plain += rp.dissipated;
    dissipated_stiff += rs.dissipated;
    EXPECT_NEAR(rs.fn - rp.fn, -k * l * stiff.stiffening->force(c / l), 1e-9 * k * l);
    if (i == n) {
      EXPECT_NEAR(HydroLaw::stored_energy(stiff, b, d) - HydroLaw::stored_energy(plain, a, d),
                  k * l * l * stiff.stiffening->energy(0.12), 1e-12);
    }
  }
  EXPECT_GT(stiff.stiffening->force(0.12), 0.1); // the stiffening did act (G(0.12) ~ 0.18)
  EXPECT_NEAR(dissipated_stiff, dissipated_plain, 1e-9 * dissipated_plain);
  EXPECT_GT(HydroLaw::tangent_ratio(stiff), 5.0); // sigma_H'(12 GPa) / M = 5.43
}

TEST(ElasticLaw, IsLinear) {
  ElasticLaw::State st;
  EXPECT_NEAR(ElasticLaw::respond({}, st, at(-3e-6)).fn, -3e-6 * k, tight);
  EXPECT_NEAR(ElasticLaw::stored_energy({}, st, at(2e-6, 1e-6)), 0.5 * k * 4e-12 + 0.25 * k * 1e-12,
              1e-20);
}

} // namespace
} // namespace sb::lattice
