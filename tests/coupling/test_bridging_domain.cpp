// The bridging-domain coupling on its verification problem, the 1D coupled bar (a = 1 m,
// c = 1 m/s): no ghost forces under a uniform strain, no work by the constraint (the leapfrog's
// energy kept), long waves through the interface without reflection, and the elastic plateau
// of a step load carried from the lattice into the continuum. Each at two element sizes: a check
// on one lucky size is not a check.
#include "coupling/coupled_bar.hpp"
#include "coupling/packet_reflection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sb::coupling {
namespace {

CoupledBarSpec bar_spec(double h_per_a) {
  CoupledBarSpec s;
  s.spacing = 1.0;
  s.mesh_size = h_per_a;
  s.z_begin = 40.0;
  s.z_end = 40.0 + 4 * h_per_a;
  s.length = s.z_end + 40 * h_per_a;
  return s;
}

// A uniform strain held by end forces is an equilibrium of both sides; the weighted forces in the
// overlap (each side's energy fades across it) must be balanced exactly by the multipliers. The
// residual after one step, as a force m v / dt over the bulk bond force M A eps, is round-off:
// 1e-10 is the bound (the sums are of O(1) terms: round-off is ~1e-15).
TEST(BridgingDomain, UniformStrainHasNoGhostForces) {
  for (double h_per_a : {1.0, 2.0, 3.0}) {
    CoupledBar bar(bar_spec(h_per_a));
    const double eps = 1e-3, T = bar.bond_stiffness() * eps; // M A eps: every bond's force
    bar.set_initial([&](double z) { return eps * z; }, [](double) { return 0.0; });
    bar.set_end_forces(-T, T);
    bar.step();
    double worst = 0;
    for (double v : bar.lattice_velocity())
      worst = std::max(worst, bar.particle_mass() * std::abs(v) / bar.dt() / T);
    EXPECT_LT(worst, 1e-10) << "h = " << h_per_a << " a";
    EXPECT_LT(bar.velocity_mismatch(), 1e-14) << "h = " << h_per_a << " a";
  }
}

// The multipliers' forces do no work (both half-step velocities satisfy the tie), so the leapfrog's
// conserved energy stays to round-off over 10^4 steps while a packet crosses the interface and
// reflects off the free ends back and forth; the bound is 0.1 %.
TEST(BridgingDomain, EnergyIsKeptOverTenThousandSteps) {
  for (double h_per_a : {1.0, 2.0}) {
    CoupledBar bar(bar_spec(h_per_a));
    const double x0 = 20, sigma = 4;
    bar.set_initial(
        [&](double z) { return 1e-3 * std::exp(-(z - x0) * (z - x0) / (2 * sigma * sigma)); },
        [&](double z) {
          return 1e-3 * (z - x0) / (sigma * sigma) *
                 std::exp(-(z - x0) * (z - x0) / (2 * sigma * sigma));
        });
    const double e0 = bar.energy();
    double worst = 0;
    for (int n = 0; n < 10000; ++n) {
      bar.step();
      worst = std::max(worst, std::abs(bar.energy() - e0) / e0);
    }
    EXPECT_LT(worst, 1e-3) << "h = " << h_per_a << " a";
    EXPECT_LT(worst, 1e-9) << "h = " << h_per_a << " a: expected round-off";
  }
}

// A packet of 20 h: the goal is below 1 % reflected for lambda >= 10 h.
TEST(BridgingDomain, TwentyElementWavesCrossWithoutReflection) {
  for (double h_per_a : {1.0, 2.0}) {
    PacketSpec p;
    p.wavelength_per_h = 20;
    p.h_per_a = h_per_a;
    const PacketResult r = measure_packet_reflection(p);
    EXPECT_LT(std::abs(r.reflected), 0.01) << "h = " << h_per_a << " a";
    EXPECT_LT(r.energy_drift, 1e-9);
  }
}

// Waves at the continuum's cutoff (lambda = 2 h) cannot enter it: they are reflected whole.
TEST(BridgingDomain, WavesTheContinuumCannotCarryAreReflected) {
  PacketSpec p;
  p.wavelength_per_h = 2;
  p.h_per_a = 2;
  const PacketResult r = measure_packet_reflection(p);
  EXPECT_GT(r.reflected, 0.9);
}

// A constant compressive end force F on the lattice sends a step wave of stress -F/A (closed form
// of the uniform elastic bar); the continuum beyond the overlap must carry it. The element stress
// oscillates behind the front (dispersion of both grids): its mean over the plateau window, which
// starts 20 a behind the front and ends before the reflection returns, within 2 % (the issue's).
TEST(BridgingDomain, StepLoadPlateauCrossesIntoTheContinuum) {
  for (double h_per_a : {1.0, 2.0}) {
    CoupledBarSpec spec = bar_spec(h_per_a);
    spec.length = spec.z_end + 200 * h_per_a;
    CoupledBar bar(spec);
    const double F = 1e-3, A = 1.0;
    bar.set_initial([](double) { return 0.0; }, [](double) { return 0.0; });
    bar.set_end_forces(F, 0.0); // pushes the first particle toward +z: compression
    const double gauge = spec.z_end + 10 * h_per_a;
    const double arrive = gauge / bar.wave_speed();
    const double reflect = (2 * spec.length - gauge) / bar.wave_speed();
    double sum = 0;
    int n = 0;
    while (bar.time() < reflect - 5) {
      bar.step();
      if (bar.time() > arrive + 20) {
        sum += bar.continuum_stress(gauge);
        ++n;
      }
    }
    ASSERT_GT(n, 100);
    EXPECT_NEAR(sum / n / (-F / A), 1.0, 0.02) << "h = " << h_per_a << " a";
  }
}

TEST(BridgingDomain, RefusesAnOverlapOffTheGrids) {
  CoupledBarSpec s = bar_spec(2.0);
  s.z_end = s.z_begin + 3.0; // not a whole number of elements
  EXPECT_THROW(CoupledBar{s}, std::invalid_argument);
}

} // namespace
} // namespace sb::coupling
