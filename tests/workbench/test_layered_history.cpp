// Exact layered 1D history (ray tracing) against hand values: arrival times = distance / c,
// plateaus = impedance match, pulse duration 2 h_flyer / c_flyer, free-surface doubling of the
// particle velocity, conservation of momentum and energy, the time the contact would go tensile.
#include "workbench/base/error.hpp"
#include "workbench/input/material.hpp"
#include "workbench/reference/impedance.hpp"
#include "workbench/reference/layered_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

double c_of(double E, double nu, double rho) {
  return sb::longitudinal_wave_speed(sb::ElasticSet{E, nu}, rho);
}
const double c_cu = c_of(130.8e9, 0.31, 8930); // 4505.8 m/s
const double c_m = c_of(40.0e9, 0.20, 2680);   // 4072.3 m/s (quasi-static marble)
const double c_p = c_of(6.1e9, 0.33, 1187);    // 2759.4 m/s
const sb::ElasticLayer copper_5mm{5e-3, 8930, c_cu};
const sb::ElasticLayer marble_2mm{2e-3, 2680, c_m}, marble_6mm{6e-3, 2680, c_m};
const sb::ElasticLayer pmma_12mm{12e-3, 1187, c_p};
const double z_cu = 8930 * c_cu, z_m = 2680 * c_m, z_p = 1187 * c_p;

// Times computed here are sums of a few h / c; arrivals agree with them to rounding (1e-12 s is
// ~1e-6 of a transit time).
constexpr double time_tol = 1e-12;

TEST(LayeredHistory, SymmetricImpactGivesSquarePulse) {
  // Same material: sigma = rho c v / 2, u = v / 2 behind the front; the flyer's release makes a
  // square pulse of exactly 2 h / c at every target point.
  const double v = 385.0, h = 2e-3, c = c_cu;
  const std::vector<sb::ElasticLayer> layers{{h, 8930, c}, {10e-3, 8930, c}};
  const double z = 3e-3;
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, v, {z}, 3.5e-6, 10e-9);
  const sb::GaugeHistory& g = hist.gauges[0];
  // Front, release; the back-face reflection returns only at (10 + 7) mm / c = 3.77 us.
  ASSERT_EQ(g.arrivals.size(), 2u);
  EXPECT_NEAR(g.arrivals[0].time, z / c, time_tol);
  EXPECT_NEAR(g.arrivals[0].stress_jump, 8930 * c * v / 2, 1e-12 * 8930 * c * v);
  EXPECT_NEAR(g.arrivals[1].time - g.arrivals[0].time, 2 * h / c, time_tol);
  EXPECT_NEAR(g.arrivals[1].stress_jump, -8930 * c * v / 2, 1e-12 * 8930 * c * v);
  EXPECT_NEAR(sb::velocity_at(g, z / c + 1e-9), v / 2, 1e-12 * v);
  EXPECT_NEAR(sb::velocity_at(g, z / c + 2 * h / c + 1e-9), 0.0, 1e-12 * v);
  // Flyer at rest after the pulse has left it: momentum fully handed over.
  const sb::LayeredHistory inside = sb::exact_layered_history(layers, v, {-1e-3}, 4e-6, 10e-9);
  EXPECT_NEAR(sb::velocity_at(inside.gauges[0], 2 * h / c + 1e-9), 0.0, 1e-12 * v);
  EXPECT_DOUBLE_EQ(inside.gauges[0].initial_velocity, v);
}

TEST(LayeredHistory, SymmetricImpactContactOpensWhenBackReflectionReturns) {
  // The square pulse reflects at the target's free back (10 mm) as tension and reaches the
  // contact at 2 * 10 mm / c: the first tensile moment.
  const double c = c_cu;
  const std::vector<sb::ElasticLayer> layers{{2e-3, 8930, c}, {10e-3, 8930, c}};
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, 385.0, {}, 10e-6, 10e-9);
  EXPECT_TRUE(hist.contact_opens);
  EXPECT_NEAR(hist.valid_until, 2 * 10e-3 / c, time_tol);
}

TEST(LayeredHistory, CopperMarblePmmaPlateausAndArrivals) {
  // Gauge 1 between the marble layers (z = 2 mm), gauge 2 at the marble/PMMA interface (8 mm).
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  const double v = 385.0, t_end = 6e-6;
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, v, {2e-3, 8e-3}, t_end, 10e-9);
  // Hand: sigma0 = v Z_Cu Z_m / (Z_Cu + Z_m) = 3.3053 GPa, transmitted 0.46167 sigma0 = 1.5260 GPa.
  EXPECT_NEAR(hist.impact_stress, 3.3053e9, 1e-4 * 3.3053e9);
  const sb::FirstPlateau p1 = sb::first_plateau(hist.gauges[0], t_end);
  const sb::FirstPlateau p2 = sb::first_plateau(hist.gauges[1], t_end);
  EXPECT_NEAR(p1.arrival_time, 2e-3 / c_m, time_tol);
  EXPECT_NEAR(p1.stress, 3.3053e9, 1e-4 * 3.3053e9);
  EXPECT_NEAR(p2.arrival_time, 8e-3 / c_m, time_tol);
  EXPECT_NEAR(p2.stress, 1.5260e9, 1e-4 * 1.526e9);
  // The marble/marble joint reflects nothing; gauge 1 next sees the flyer's release, which leaves
  // the contact at 2 h_Cu / c_Cu: the plateau lasts exactly the flyer's round trip.
  EXPECT_NEAR(p1.until - p1.arrival_time, 2 * 5e-3 / c_cu, time_tol);
  // Release transmitted Cu -> marble: jump T(Cu->m) (-sigma0), T = 2 Z_m/(Z_Cu+Z_m) = 0.42676.
  const double t_cu_m = 2 * z_m / (z_cu + z_m);
  EXPECT_NEAR(sb::stress_at(hist.gauges[0], p1.until + 1e-9), hist.impact_stress * (1 - t_cu_m),
              1e-12 * hist.impact_stress);
  // Particle velocity behind the first front: sigma / Z.
  EXPECT_NEAR(p1.particle_velocity, p1.stress / z_m, 1e-9);
}

TEST(LayeredHistory, GaugeOnInterfaceIsContinuous) {
  // Stress and velocity are continuous across the marble/PMMA interface: gauges just either side
  // (1 um, 0.25/0.36 ns of travel) agree with the one on it once the fronts have passed.
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  const double eps = 1e-6;
  const sb::LayeredHistory hist =
      sb::exact_layered_history(layers, 385.0, {8e-3 - eps, 8e-3, 8e-3 + eps}, 3e-6, 10e-9);
  EXPECT_EQ(hist.gauges[1].interface, 3);
  const double t = 8e-3 / c_m + 5e-9;
  const double on = sb::stress_at(hist.gauges[1], t);
  EXPECT_NEAR(sb::stress_at(hist.gauges[0], t), on, 1e-12 * on);
  EXPECT_NEAR(sb::stress_at(hist.gauges[2], t), on, 1e-12 * on);
  EXPECT_NEAR(sb::velocity_at(hist.gauges[0], t), sb::velocity_at(hist.gauges[1], t), 1e-9);
  EXPECT_NEAR(sb::velocity_at(hist.gauges[2], t), sb::velocity_at(hist.gauges[1], t), 1e-9);
  // The contact face itself carries sigma0 from t = 0.
  const sb::LayeredHistory face = sb::exact_layered_history(layers, 385.0, {0.0}, 1e-6, 10e-9);
  EXPECT_EQ(face.gauges[0].interface, 1);
  EXPECT_NEAR(face.gauges[0].stress[0], face.impact_stress, 1e-12 * face.impact_stress);
}

TEST(LayeredHistory, FreeSurfaceDoublesParticleVelocity) {
  // Cu on an 8 mm marble plate: the back face stays stress-free and jumps to 2 u*, u* = sigma0/Z_m.
  const std::vector<sb::ElasticLayer> layers{copper_5mm, {8e-3, 2680, c_m}};
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, 385.0, {8e-3}, 2.5e-6, 10e-9);
  const sb::GaugeHistory& back = hist.gauges[0];
  const double t_arrive = 8e-3 / c_m, u_star = hist.impact_stress / z_m;
  EXPECT_NEAR(sb::velocity_at(back, t_arrive - 1e-9), 0.0, 1e-12);
  EXPECT_NEAR(sb::velocity_at(back, t_arrive + 1e-9), 2 * u_star, 1e-9 * u_star);
  for (double s : back.stress)
    EXPECT_NEAR(s, 0.0, 1e-12 * hist.impact_stress);
  const sb::FirstPlateau p = sb::first_plateau(back, 2.5e-6);
  EXPECT_NEAR(p.arrival_time, t_arrive, time_tol);
  EXPECT_NEAR(p.particle_velocity, 2 * u_star, 1e-9 * u_star);
}

TEST(LayeredHistory, ContactGoesTensileWhenPmmaReleaseReturns) {
  // Hand: the marble/PMMA reflection R = -0.53833 sends tension back; it reaches the contact at
  // 2 * 8 mm / c_m = 3.929 us, when the contact holds sigma0 (1 - T(Cu->m)) = 0.573 sigma0 (the
  // flyer release came at 2.219 us, its echo is due at 4.438 us). Jump there:
  // T(m->Cu) R sigma0 = 1.573 * (-0.538) sigma0 = -0.847 sigma0 -> tensile.
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, 385.0, {}, 10e-6, 10e-9);
  EXPECT_TRUE(hist.contact_opens);
  EXPECT_NEAR(hist.valid_until, 2 * 8e-3 / c_m, time_tol);
  // Shorter run: no tension before t_end, the history is valid to the end.
  const sb::LayeredHistory short_run = sb::exact_layered_history(layers, 385.0, {}, 3.5e-6, 10e-9);
  EXPECT_FALSE(short_run.contact_opens);
  EXPECT_DOUBLE_EQ(short_run.valid_until, 3.5e-6);
}

TEST(LayeredHistory, MomentumAndEnergyAreConserved) {
  // The bonded stack is closed and lossless (the conservation holds for the bonded solution even
  // after valid_until): at any time sum rho u dz = rho_Cu h_Cu v and
  // sum (sigma^2 / (2 rho c^2) + rho u^2 / 2) dz = rho_Cu h_Cu v^2 / 2. Fields sampled at cell
  // midpoints (dz = 0.25 um): a front inside a cell misplaces at most rho |du| dz / 2 <=
  // rho_Cu v dz / 2 of momentum, i.e. dz / (2 h_Cu) = 2.5e-5 relative (same bound for energy);
  // with fewer than 40 fronts traced in all, the error is below 1e-3.
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  const double v = 385.0, t = 7.3e-6;
  const double z0 = -5e-3, z1 = 20e-3, dz = 0.25e-6;
  std::vector<double> zs;
  for (double z = z0 + dz / 2; z < z1; z += dz)
    zs.push_back(z);
  const sb::LayeredHistory hist = sb::exact_layered_history(layers, v, zs, t, t);
  double momentum = 0, energy = 0;
  for (const sb::GaugeHistory& g : hist.gauges) {
    const sb::ElasticLayer& l = g.z < 0 ? copper_5mm : g.z < 8e-3 ? marble_2mm : pmma_12mm;
    const double s = sb::stress_at(g, t), u = sb::velocity_at(g, t);
    const double modulus = l.density * l.longitudinal_speed * l.longitudinal_speed;
    momentum += l.density * u * dz;
    energy += (s * s / (2 * modulus) + 0.5 * l.density * u * u) * dz;
  }
  const double p0 = 8930 * 5e-3 * v, e0 = 0.5 * 8930 * 5e-3 * v * v;
  EXPECT_NEAR(momentum, p0, 1e-3 * p0);
  EXPECT_NEAR(energy, e0, 1e-3 * e0);
  EXPECT_GT(hist.fronts_traced, 20u); // many reflections took part
  EXPECT_LT(hist.fronts_traced, 40u); // the premise of the tolerance
}

TEST(LayeredHistory, SampledGridMatchesExactArrivals) {
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  const double dt = 10e-9, t_end = 8e-6;
  const sb::LayeredHistory hist =
      sb::exact_layered_history(layers, 385.0, {2e-3, 14e-3}, t_end, dt);
  ASSERT_EQ(hist.time.size(), 801u); // 0, 10 ns, ..., 8 us
  for (const sb::GaugeHistory& g : hist.gauges)
    for (size_t i = 0; i < hist.time.size(); i += 37)
      EXPECT_DOUBLE_EQ(g.stress[i], sb::stress_at(g, hist.time[i]));
  // Gauge in PMMA at 14 mm: arrival 8 mm / c_m + 6 mm / c_p.
  EXPECT_NEAR(sb::first_plateau(hist.gauges[1], t_end).arrival_time, 8e-3 / c_m + 6e-3 / c_p,
              time_tol);
}

TEST(LayeredHistory, BadInputIsRefused) {
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm};
  EXPECT_THROW(sb::exact_layered_history({copper_5mm}, 385.0, {}, 1e-6, 1e-8), sb::InputError);
  EXPECT_THROW(sb::exact_layered_history(layers, 0.0, {}, 1e-6, 1e-8), sb::InputError);
  EXPECT_THROW(sb::exact_layered_history(layers, 385.0, {3e-3}, 1e-6, 1e-8), sb::InputError);
  EXPECT_THROW(sb::exact_layered_history(layers, 385.0, {-6e-3}, 1e-6, 1e-8), sb::InputError);
  EXPECT_THROW(sb::exact_layered_history(layers, 385.0, {}, 1e-6, 0.0), sb::InputError);
  EXPECT_THROW(sb::exact_layered_history({copper_5mm, {2e-3, 2680, -1}}, 385.0, {}, 1e-6, 1e-8),
               sb::InputError);
}

TEST(LayeredHistory, RunawayFrontCountIsAnError) {
  // 955 fronts are needed for Cu/marble/PMMA to 20 us; a cap of 100 must stop with RunError.
  const std::vector<sb::ElasticLayer> layers{copper_5mm, marble_2mm, marble_6mm, pmma_12mm};
  sb::LayeredHistoryOptions opt;
  opt.max_fronts = 100;
  EXPECT_THROW(sb::exact_layered_history(layers, 385.0, {}, 20e-6, 1e-8, opt), sb::RunError);
  EXPECT_NO_THROW(sb::exact_layered_history(layers, 385.0, {}, 20e-6, 1e-8));
}

} // namespace
