// Gauge analysis on synthetic signals whose answers are known in closed form, and on the exact
// layered history (a second, independent source of signals).
#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/material.hpp"
#include "workbench/reference/layered_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

constexpr double P = 2.0e9;   // plateau, Pa
constexpr double t0 = 1.0e-6; // start of the rise, s
constexpr double tr = 0.2e-6; // rise and fall duration, s
constexpr double t1 = 3.0e-6; // start of the fall, s
constexpr double dt = 1e-9;   // sampling, s

/// Ramp-plateau-ramp: 0, linear rise over tr, P until t1, linear fall over tr, 0.
double trapezoid(double t) {
  if (t <= t0 || t >= t1 + tr) return 0.0;
  if (t < t0 + tr) return P * (t - t0) / tr;
  if (t <= t1) return P;
  return P * (1.0 - (t - t1) / tr);
}

struct Signal {
  std::vector<double> time, stress;
};

Signal sample(double shift, double noise_sd, unsigned seed) {
  Signal s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_sd);
  for (int i = 0; i <= 6000; ++i) {
    const double t = i * dt;
    s.time.push_back(t);
    s.stress.push_back(trapezoid(t - shift) + (noise_sd > 0 ? noise(rng) : 0.0));
  }
  return s;
}

TEST(GaugeAnalysis, CleanTrapezoidHasExactFigures) {
  // Linear interpolation is exact on the linear ramps, so the figures are exact up to rounding
  // (1e-15 s on microsecond times): arrival t0 + tr/2, t10/t90 at 0.1/0.9 of the ramp,
  // release t1 + tr/2, duration t1 - t0, plateau P.
  const Signal s = sample(0.0, 0.0, 1);
  const sb::GaugeMetrics m = sb::analyse_gauge(s.time, s.stress);
  EXPECT_DOUBLE_EQ(m.peak, P);
  EXPECT_NEAR(m.arrival_time, t0 + 0.5 * tr, 1e-15);
  EXPECT_NEAR(m.t10, t0 + 0.1 * tr, 1e-15);
  EXPECT_NEAR(m.t90, t0 + 0.9 * tr, 1e-15);
  EXPECT_NEAR(m.rise_time, 0.8 * tr, 1e-15);
  ASSERT_TRUE(m.pulse_duration.has_value());
  EXPECT_NEAR(*m.release_time, t1 + 0.5 * tr, 1e-15);
  EXPECT_NEAR(*m.pulse_duration, t1 - t0, 1e-15);
  EXPECT_DOUBLE_EQ(m.plateau, P);
  // The flat run is the whole top of the trapezoid, widened by the band (+-5 % of P is 10 ns of
  // ramp on each side) and shortened by nothing else.
  EXPECT_NEAR(m.plateau_start, t0 + 0.9 * tr, 1.5 * dt);
  EXPECT_NEAR(m.plateau_end, t1 + 0.1 * tr, 1.5 * dt);
}

TEST(GaugeAnalysis, NoisyTrapezoid) {
  // Gaussian noise of sd = 0.5 % P. On a ramp of slope P / tr a stress error e shifts a crossing
  // by e tr / P: sd 1 ns; 5 sd = 5 ns bounds one crossing. Levels scale with the measured peak
  // Pm, so the expected crossings use Pm. Peak: P <= Pm <= P + 5 sd (max of ~2000 samples is
  // ~3.5 sd). Plateau: median of ~2000 samples, sd ~ 1.25 * 0.005 P / 45 = 1.4e-4 P; 1e-3 P is 7
  // sd.
  const double sd = 0.005 * P;
  const Signal s = sample(0.0, sd, 42);
  const sb::GaugeMetrics m = sb::analyse_gauge(s.time, s.stress);
  EXPECT_GE(m.peak, P);
  EXPECT_LE(m.peak, P + 5 * sd);
  const double r = m.peak / P;
  EXPECT_NEAR(m.arrival_time, t0 + 0.5 * r * tr, 5e-9);
  EXPECT_NEAR(m.rise_time, 0.8 * r * tr, 10e-9);
  ASSERT_TRUE(m.pulse_duration.has_value());
  EXPECT_NEAR(*m.pulse_duration, (t1 + (1 - 0.5 * r) * tr) - (t0 + 0.5 * r * tr), 10e-9);
  EXPECT_NEAR(m.plateau, P, 1e-3 * P);
  EXPECT_LT(m.plateau_start, t0 + tr + 0.1e-6); // the run covers most of the 2 us top
  EXPECT_GT(m.plateau_end, t1 - 0.1e-6);
}

TEST(GaugeAnalysis, WaveSpeedAndHugoniotFromShiftedCopies) {
  // Gauges 6 mm apart, the copy shifted by 1.5 us: Us = 4000 m/s, up = P / (rho0 Us) =
  // 2e9 / (2680 * 4000) = 186.57 m/s.
  const double rho0 = 2680, z1 = 2e-3, z2 = 8e-3, shift = 1.5e-6;
  {
    const Signal a = sample(0.0, 0.0, 1), b = sample(shift, 0.0, 2);
    const sb::GaugeMetrics ma = sb::analyse_gauge(a.time, a.stress);
    const sb::GaugeMetrics mb = sb::analyse_gauge(b.time, b.stress);
    // Exact up to rounding of the arrival times (1e-15 s over 1.5 us).
    EXPECT_NEAR(sb::wave_speed(z1, ma.arrival_time, z2, mb.arrival_time), 4000.0, 1e-6);
    const sb::HugoniotPoint h = sb::hugoniot_point(ma, z1, mb, z2, rho0);
    EXPECT_NEAR(h.Us, 4000.0, 1e-6);
    EXPECT_NEAR(h.up, 186.567, 1e-3);
    EXPECT_DOUBLE_EQ(h.stress, P);
  }
  {
    // Independent noise of sd 0.5 % P on both: each arrival within 5 ns (see above) plus up to
    // 0.5 * (5 sd / P) * tr = 2.5 ns from the two peaks differing: |d(dt)| <= 12.5 ns of 1.5 us,
    // 0.83 %; 1 % on Us and (with the plateau's 0.1 %) 1.1 % on up.
    const Signal a = sample(0.0, 0.005 * P, 7), b = sample(shift, 0.005 * P, 8);
    const sb::HugoniotPoint h = sb::hugoniot_point(sb::analyse_gauge(a.time, a.stress), z1,
                                                   sb::analyse_gauge(b.time, b.stress), z2, rho0);
    EXPECT_NEAR(h.Us, 4000.0, 0.01 * 4000.0);
    EXPECT_NEAR(h.up, 186.567, 0.011 * 186.567);
  }
}

TEST(GaugeAnalysis, PlateauIgnoresFrontOvershootAndPrecursor) {
  // A 1.3 P spike for 50 ns at the front, then P for 2 us: the peak is the spike, the plateau P.
  // A 0.3 P precursor for 1 us before the main wave stays below 50 % and is not the plateau.
  Signal s;
  for (int i = 0; i <= 5000; ++i) {
    const double t = i * dt;
    double v = 0;
    if (t >= 0.5e-6 && t < 1.5e-6) v = 0.3 * P;
    if (t >= 1.5e-6 && t < 1.55e-6) v = 1.3 * P;
    if (t >= 1.55e-6 && t < 3.55e-6) v = P;
    s.time.push_back(t);
    s.stress.push_back(v);
  }
  const sb::GaugeMetrics m = sb::analyse_gauge(s.time, s.stress);
  EXPECT_DOUBLE_EQ(m.peak, 1.3 * P);
  EXPECT_DOUBLE_EQ(m.plateau, P);
  // 0.65 P is crossed inside the sample interval of the jump 0.3 P -> 1.3 P ending at 1.5 us:
  // interpolated at (0.65 - 0.3) / (1.3 - 0.3) of it.
  EXPECT_NEAR(m.arrival_time, 1.5e-6 - dt + 0.35 * dt, 1e-15);
  ASSERT_TRUE(m.pulse_duration.has_value());
  EXPECT_NEAR(*m.release_time, 3.55e-6 - dt + (P - 0.65 * P) / P * dt, 1e-15);
}

TEST(GaugeAnalysis, ExactLayeredHistoryReadsBackItsOwnFigures) {
  // Cu (5 mm) on quasi-static marble: gauge at 2 mm sampled every 10 ns. A step between two
  // samples is read as arriving halfway, so arrival is within dt of the exact 2 mm / c_m; the
  // plateau is the impedance-match stress exactly (constant samples).
  const double c_cu = sb::longitudinal_wave_speed({130.8e9, 0.31}, 8930);
  const double c_m = sb::longitudinal_wave_speed({40.0e9, 0.20}, 2680);
  const double dt_out = 10e-9;
  const sb::LayeredHistory h = sb::exact_layered_history({{5e-3, 8930, c_cu}, {8e-3, 2680, c_m}},
                                                         385.0, {2e-3}, 6e-6, dt_out);
  const sb::GaugeMetrics m = sb::analyse_gauge(h.time, h.gauges[0].stress);
  EXPECT_NEAR(m.arrival_time, 2e-3 / c_m, dt_out);
  EXPECT_DOUBLE_EQ(m.plateau, h.impact_stress);
  EXPECT_DOUBLE_EQ(m.peak, h.impact_stress);
  // Symmetric Cu on Cu: square pulse of 2 h / c, read back within one sample.
  const sb::LayeredHistory sym = sb::exact_layered_history(
      {{2e-3, 8930, c_cu}, {10e-3, 8930, c_cu}}, 385.0, {3e-3}, 3.5e-6, dt_out);
  const sb::GaugeMetrics ms = sb::analyse_gauge(sym.time, sym.gauges[0].stress);
  ASSERT_TRUE(ms.pulse_duration.has_value());
  EXPECT_NEAR(*ms.pulse_duration, 2 * 2e-3 / c_cu, dt_out);
  EXPECT_NEAR(ms.plateau, 8930 * c_cu * 385.0 / 2, 1e-9 * ms.plateau);
}

TEST(GaugeAnalysis, BadSignalsAreRefused) {
  const std::vector<double> t{0, 1e-9, 2e-9, 3e-9}, s{0, 1e9, 1e9, 0};
  EXPECT_NO_THROW(sb::analyse_gauge(t, s));
  EXPECT_THROW(sb::analyse_gauge({}, {}), sb::InputError);
  EXPECT_THROW(sb::analyse_gauge(t, {0, 0, 0, 0}), sb::InputError);          // all zero
  EXPECT_THROW(sb::analyse_gauge({0, 2e-9, 1e-9, 3e-9}, s), sb::InputError); // time goes back
  EXPECT_THROW(sb::analyse_gauge({0, 1e-9, 1e-9, 3e-9}, s), sb::InputError); // repeated time
  EXPECT_THROW(sb::analyse_gauge(t, {0, 1e9, 1e9}), sb::InputError);         // sizes differ
  EXPECT_THROW(sb::analyse_gauge({0, 1e-9}, {0, 1e9}), sb::InputError);      // too short
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sb::analyse_gauge(t, {0, nan, 1e9, 0}), sb::InputError);
  EXPECT_THROW(sb::wave_speed(0.0, 1e-6, 1e-3, 1e-6), sb::InputError); // same arrival
  EXPECT_THROW(sb::wave_speed(0.0, 2e-6, 1e-3, 1e-6), sb::InputError); // backwards
  EXPECT_THROW(sb::hugoniot_point(0.0, 0.0, 1e-3, 1e-6, 1e9, 0.0), sb::InputError);
}

} // namespace

namespace {

// A front of rise time `rise` (a smooth step: 0.1 -> 0.9 over ~rise) arriving at `t0`.
double step(double t, double t0, double rise) {
  return 0.5 * (1.0 + std::tanh((t - t0) / (rise / 2.197)));
}

struct Pair {
  std::vector<double> t, s1, s2;
};

// Two gauges 4 mm apart, 10 ns samples over 6 us.
template <class F1, class F2> Pair sampled(F1 f1, F2 f2) {
  Pair p;
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 1e-8;
    p.t.push_back(t);
    p.s1.push_back(f1(t));
    p.s2.push_back(f2(t));
  }
  return p;
}

} // namespace

// The steady-wave classifier on synthetic histories with known answers (the test).
TEST(WaveStructure, SteadyRampAndTwoWaveHistoriesAreToldApart) {
  const double z1 = 2e-3, z2 = 6e-3, c = 4000; // 1 us between the gauges
  // Steady: the same front shifted by dz / c (its amplitude may differ: an interface gauge).
  const Pair steady = sampled([&](double t) { return 2e9 * step(t, 1e-6, 0.2e-6); },
                              [&](double t) { return 1.5e9 * step(t, 2e-6, 0.2e-6); });
  const sb::WaveStructure s = sb::classify_wave(steady.t, steady.s1, z1, steady.t, steady.s2, z2);
  EXPECT_EQ(s.kind, "steady") << s.why;
  EXPECT_NEAR(s.main_speed, c, 0.01 * c); // 10 ns samples on a 1 us transit: 1 %
  // Ramp: the rise time grows from 0.2 to 0.6 us between the gauges.
  const Pair ramp = sampled([&](double t) { return 2e9 * step(t, 1e-6, 0.2e-6); },
                            [&](double t) { return 2e9 * step(t, 2e-6, 0.6e-6); });
  EXPECT_EQ(sb::classify_wave(ramp.t, ramp.s1, z1, ramp.t, ramp.s2, z2).kind, "ramp");
  // Two waves: a precursor of 0.3 GPa at 6000 m/s, then the main wave to 2 GPa at 3000 m/s.
  const auto two = [&](double z) {
    return [=](double t) {
      return 0.3e9 * step(t, 0.5e-6 + z / 6000, 0.05e-6) +
             1.7e9 * step(t, 0.5e-6 + z / 3000, 0.05e-6);
    };
  };
  const Pair tw = sampled(two(z1), two(z2));
  const sb::WaveStructure w = sb::classify_wave(tw.t, tw.s1, z1, tw.t, tw.s2, z2);
  ASSERT_EQ(w.kind, "two_wave") << w.why;
  // Each wave's speed to 2 %: the foot (5 % of the peak) and the mid level are taken on smooth
  // fronts 50 ns wide, sampled every 10 ns.
  EXPECT_NEAR(w.precursor_speed, 6000, 0.02 * 6000) << w.why;
  EXPECT_NEAR(w.main_speed, 3000, 0.02 * 3000) << w.why;
  EXPECT_NEAR(w.precursor_level, 0.15, 0.01);
  // Told the layer's c_L, the same shoulder (read at 5998 m/s) is a precursor for c_L = 6000 and
  // 5700 m/s (1.052 c_L, inside the 10 % tolerance) and a foot, not a precursor, for 5300 m/s
  // (1.132 c_L) and 5000 m/s: no elastic wave of that layer runs at 6000 m/s. The front is then
  // judged on its rise times like any other.
  sb::WaveRule rule;
  rule.elastic_speed = 6000;
  EXPECT_EQ(sb::classify_wave(tw.t, tw.s1, z1, tw.t, tw.s2, z2, rule).kind, "two_wave");
  rule.elastic_speed = 5700;
  EXPECT_EQ(sb::classify_wave(tw.t, tw.s1, z1, tw.t, tw.s2, z2, rule).kind, "two_wave");
  rule.elastic_speed = 5300;
  EXPECT_NE(sb::classify_wave(tw.t, tw.s1, z1, tw.t, tw.s2, z2, rule).kind, "two_wave");
  rule.elastic_speed = 5000;
  const sb::WaveStructure f = sb::classify_wave(tw.t, tw.s1, z1, tw.t, tw.s2, z2, rule);
  // Judged on its rise times instead: 10-90 % spans the gap between the two steps, 0.33 us at
  // the first gauge and 1 us at the second, so the front spreads: a ramp.
  EXPECT_EQ(f.kind, "ramp") << f.why;
  EXPECT_NE(f.why.find("faster than the layer's elastic wave speed 5000 m/s allows (5500)"),
            std::string::npos)
      << f.why;
  EXPECT_EQ(f.precursor_speed, 0);
  // A shoulder that does not run ahead of the wave behind it: the upstream gauge's foot is a
  // slow 0.2 GPa ramp centred at 0.8 us, so the foot speed (4 mm from about 0.8 to 1.9 us, about
  // 3700 m/s) is below the main wave's (1.5 to 2.2 us, 5714 m/s): no precursor, whatever c_L.
  const Pair late = sampled(
      [&](double t) { return 0.2e9 * step(t, 0.8e-6, 0.8e-6) + 1.8e9 * step(t, 1.5e-6, 0.05e-6); },
      [&](double t) {
        return 0.6e9 * step(t, 1.9e-6, 0.05e-6) + 1.4e9 * step(t, 2.2e-6, 0.05e-6);
      });
  const sb::WaveStructure n = sb::classify_wave(late.t, late.s1, z1, late.t, late.s2, z2);
  EXPECT_NE(n.kind, "two_wave") << n.why;
  EXPECT_NE(n.why.find("not ahead of its main wave"), std::string::npos) << n.why;
}
