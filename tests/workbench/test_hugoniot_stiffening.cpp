// The Hugoniot stiffening (workbench/physics/hugoniot_stiffening.hpp) against independent
// references: the orientation average of the stiffened springs, taken here by brute-force
// quadrature over mu = n_z, against the card's Hugoniot sigma_H = rho0 C0^2 eta / (1 - s eta)^2
// (closed form), the stored energy against the integral of the force, and the error lines.
#include "workbench/base/error.hpp"
#include "workbench/physics/hugoniot_stiffening.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace sb {
namespace {

// The marble of cases/materials/marble.toml at d = 1 mm: Us = 2.62 + 3.319 up km/s, E = 40 GPa,
// nu = 0.2; u_c1 = 0.03 mm, u_c2 = 0.1 mm, beta 0.1 / 0.
const LinearHugoniot kMarble{2680.0, 2620.0, 3.319};
const TriLinearStrains kTri{0.03, 0.10, 0.1, 0.0};

double tri(double e, const TriLinearStrains& t = kTri) {
  if (e <= t.c1) return e;
  if (e <= t.c2) return t.c1 + t.b1 * (e - t.c1);
  return t.c1 + t.b1 * (t.c2 - t.c1) + t.b2 * (e - t.c2);
}

/// A <n_z^2 F(eta n_z^2)> + 2 B / 15 eta by the midpoint rule in mu (2e5 points: the kinks of F
/// cost O(1/N^2) each, far below the tolerances below).
double quadrature_stress(const HugoniotStiffening& h, BundleConstants b, double eta, bool stiff) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double mu = (i + 0.5) / n, e = eta * mu * mu;
    sum += mu * mu * (tri(e) + (stiff ? h.force(e) : 0.0));
  }
  return b.A * sum / n + 2.0 * b.B / 15.0 * eta;
}

TEST(HugoniotStiffening, IsotropicSpringsFollowTheHugoniotBeyondTheOnset) {
  const auto b = BundleConstants::from_young(40e9, 0.2);
  EXPECT_NEAR(b.A, 200e9, 1e-3); // A = 9 lambda + 6 mu with lambda = 11.11, mu = 16.67 GPa
  EXPECT_NEAR(b.B, 33.333e9, 1e7);
  const HugoniotStiffening h(kMarble, b, kTri, 12e9, "test");
  EXPECT_NEAR(h.end(), kMarble.compression_at_stress(12e9), 1e-15);
  EXPECT_NEAR(kMarble.stress_at_compression(h.end()), 12e9, 1.0);
  // Below the onset the springs alone (closed form against quadrature) lie above the Hugoniot.
  for (double eta : {0.01, 0.03, 0.05, 0.065}) { // the ramp starts at 0.95 eta_x = 0.0666
    EXPECT_NEAR(h.springs_uniaxial_stress(eta), quadrature_stress(h, b, eta, false), 1e-6 * 1e9);
    EXPECT_GT(h.springs_uniaxial_stress(eta), kMarble.stress_at_compression(eta));
    EXPECT_EQ(h.force(eta), 0.0);
  }
  // Beyond it the stiffened springs carry sigma_H. The ramp that replaces G's step at eta_x
  // (7.0 %) adds O(w^2 G') there: +0.52 % at eta = 0.075, +0.38 % at 0.083, +0.20 % at 0.1,
  // +0.04 % at 0.15 (measured); the bounds follow that decay with some room. A calibration error
  // would show at the percent level everywhere.
  for (const auto [eta, tol] : std::vector<std::pair<double, double>>{
           {0.075, 7e-3}, {0.083, 5e-3}, {0.1, 3e-3}, {0.12, 2e-3}, {0.15, 1e-3}}) {
    const double sH = kMarble.stress_at_compression(eta);
    EXPECT_GT(quadrature_stress(h, b, eta, true) / sH, 1.0) << "eta " << eta;
    EXPECT_NEAR(quadrature_stress(h, b, eta, true) / sH, 1.0, tol) << "eta " << eta;
  }
  // The stable steps' factors: sigma_H'(end) / M, M = lambda + 2 mu = 44.44 GPa (lattice), and
  // 1 + dP'(end) / M with dP' = sigma_H' - sigma_b' (continuum), sigma_b' by a difference here.
  const double M = 44.444e9, e = h.end(), de = 1e-6;
  EXPECT_NEAR(h.tangent_ratio(), kMarble.slope_at_compression(e) / M, 1e-3);
  const double sb_slope =
      (h.springs_uniaxial_stress(e + de) - h.springs_uniaxial_stress(e - de)) / (2 * de);
  EXPECT_NEAR(h.pressure_tangent_ratio(), 1.0 + (kMarble.slope_at_compression(e) - sb_slope) / M,
              1e-3);
}

// A card with negative shear springs (copper: nu = 0.31, B < 0) whose springs go flat at the
// first yield (the seed's ideal elasto-plastic copper: u_c1 = 0.001 mm, beta 0). Both methods
// switch the negative shear springs off once a spring near them yields (law_hydro.hpp,
// law_rock.hpp), which in uniaxial strain is at eta = c1: the quadrature drops the B term there,
// and the stiffened springs follow the card's Hugoniot (LASL: 3.94 km/s, 1.49).
TEST(HugoniotStiffening, NegativeShearSpringsOffBeyondTheYieldAreLeftOutOfTheCalibration) {
  const LinearHugoniot copper{8930.0, 3940.0, 1.49};
  const TriLinearStrains t{0.001, 0.2, 0.0, 0.0};
  const auto b = BundleConstants::from_young(130.8e9, 0.31);
  ASSERT_LT(b.B, 0.0);
  const HugoniotStiffening h(copper, b, t, 12e9, "test");
  const auto stress = [&](double eta) {
    const int n = 200000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double mu = (i + 0.5) / n, e = eta * mu * mu;
      sum += mu * mu * (tri(e, t) + h.force(e));
    }
    return b.A * sum / n + (eta <= t.c1 ? 2.0 * b.B / 15.0 * eta : 0.0);
  };
  // The springs alone level off at A c1 / 3 = 0.344 GPa (A = 1032.6 GPa): sigma_H overtakes them
  // at 0.22 %, well beyond c1 = 0.1 % (the switch-off).
  EXPECT_NEAR(h.crossing(), copper.compression_at_stress(h.springs_uniaxial_stress(h.crossing())),
              1e-9);
  EXPECT_LT(h.crossing(), 0.0025);
  // Beyond the ramp (1.05 x 0.22 %) and up to 6 % (10 GPa; 12 GPa is at 6.96 %) within 0.1 %: the
  // calibration's own error is O(w^2 G') at the ramp and falls off beyond it as for marble (test
  // above). With the B term left in, G is too large by the switched-off term: the lattice's copper
  // block in `shockbench material` is then 22 % above sigma_H at eta = 2 %.
  ASSERT_GT(h.end(), 0.06);
  for (double eta : {0.005, 0.01, 0.02, 0.04, 0.06}) {
    const double sH = copper.stress_at_compression(eta);
    EXPECT_NEAR(stress(eta) / sH, 1.0, 1e-3) << "eta " << eta;
  }
}

TEST(HugoniotStiffening, StoredEnergyIsTheIntegralOfTheForce) {
  const HugoniotStiffening h(kMarble, BundleConstants::from_young(40e9, 0.2), kTri, 12e9, "test");
  // Simpson on a fine grid of the (piecewise linear) force, past the end too (linear there).
  for (double e : {0.08, 0.12, 0.16, 0.2}) {
    const int n = 20000;
    const double a = h.onset(), w = (e - a) / n;
    double sum = h.force(a) + h.force(e);
    for (int i = 1; i < n; ++i)
      sum += (i % 2 ? 4.0 : 2.0) * h.force(a + i * w);
    EXPECT_NEAR(h.energy(e), sum * w / 3.0, 1e-7 * h.energy(e)) << "e " << e;
  }
  // Past the end the force goes on at its last tangent: continuous, still rising.
  EXPECT_NEAR(h.force(h.end() * (1 + 1e-12)), h.force(h.end() * (1 - 1e-12)), 1e-6);
  EXPECT_GT(h.force(1.2 * h.end()), h.force(h.end()));
}

// The continuum's form of the same excess, a pressure of the volumetric compression: the bundle's
// uniaxial stress plus it is sigma_H beyond the crossing and the springs' own curve before it;
// its energy is its integral (Simpson here).
TEST(HugoniotStiffening, PressureFormCarriesTheSameExcess) {
  const auto b = BundleConstants::from_young(40e9, 0.2);
  const HugoniotStiffening h(kMarble, b, kTri, 12e9, "test");
  EXPECT_NEAR(h.crossing(), 0.0701, 1e-4); // sigma_H = sigma_b = 2.19 GPa there
  EXPECT_EQ(h.pressure(0.95 * h.crossing()), 0.0);
  // 1e-5: the table's linear interpolation across its 2048 intervals (the excess is smooth).
  for (double eta : {0.075, 0.083, 0.1, 0.12, 0.15}) {
    const double sH = kMarble.stress_at_compression(eta);
    EXPECT_NEAR((h.springs_uniaxial_stress(eta) + h.pressure(eta)) / sH, 1.0, 1e-5) << eta;
  }
  for (double eta : {0.09, 0.15, 0.18}) {
    const int n = 20000;
    const double a = h.crossing(), w = (eta - a) / n;
    double sum = h.pressure(a) + h.pressure(eta);
    for (int i = 1; i < n; ++i)
      sum += (i % 2 ? 4.0 : 2.0) * h.pressure(a + i * w);
    EXPECT_NEAR(h.pressure_energy(eta), sum * w / 3.0, 1e-7 * h.pressure_energy(eta)) << eta;
  }
}

TEST(HugoniotStiffening, SaysWhyItCannotFollowTheHugoniot) {
  const auto b = BundleConstants::from_young(40e9, 0.2);
  try {
    HugoniotStiffening(kMarble, b, kTri, 1e9, "bodies.m: lattice law 'hydro'");
    FAIL() << "1 GPa lies below the springs' own curve";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies.m: lattice law 'hydro': lattice.hugoniot_stress "
                                         "= 1 GPa: the card's Hugoniot stays below"),
              std::string::npos)
        << e.what();
  }
  // sigma_H(0.9 / s) = 499 GPa: beyond the Hugoniot's range.
  EXPECT_THROW(HugoniotStiffening(kMarble, b, kTri, 1000e9, "x"), InputError);
  EXPECT_THROW(HugoniotStiffening(kMarble, b, {0.03, 0.1, -0.1, 0.0}, 12e9, "x"), InputError);
  // A card without u_c2 (infinite: the first yield's slope for ever) calibrates too.
  const double inf = std::numeric_limits<double>::infinity();
  const HugoniotStiffening no_c2(kMarble, b, {0.03, inf, 0.1, 0.0}, 12e9, "x");
  EXPECT_GT(no_c2.crossing(), 0.03);
  EXPECT_TRUE(std::isfinite(no_c2.force(0.12)));
}

} // namespace
} // namespace sb
