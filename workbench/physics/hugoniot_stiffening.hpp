// The Hugoniot stiffening of the hydro-compressive springs (issue 12, item 5): an extra,
// reversible compressive force G(e) on every normal spring, in strain units (force / (k l) at
// compression strain e = c / l), chosen so that an isotropic set of springs with the seed's
// tri-linear envelope plus G follows a material's shock Hugoniot in uniaxial strain.
//
// Under uniaxial strain eta along z a spring along n sees the compression e = eta n_z^2; with A
// the normal springs' constant and B the shear springs' of the spring bundle (the continuum image
// of the lattice, continuum/spring_bundle.hpp: A = 9 lambda + 6 mu, B = 6 (mu - lambda)) the
// stress is
//   sigma_zz(eta) = A <n_z^2 f(eta n_z^2)> + 2 B / 15 eta,   <.> over the sphere = int_0^1 . dmu,
// without the B term beyond the first yield (eta > c1) where B < 0: both methods switch negative
// shear springs off there (a copper card's springs, capped at c1, would otherwise pull the curve
// below zero, and the calibration would add that pull to G: with the term kept, the lattice's
// copper block is 22 % above its Hugoniot at eta = 2 %).
// For a force law T(eta) = <n_z^2 F(eta n_z^2)> the inverse is exact (differentiate
// 2 eta^(3/2) T = int_0^eta y^(1/2) F(y) dy):  F(e) = 3 T(e) + 2 e T'(e).
// So with sigma_b(eta) the uniaxial stress of the tri-linear springs and shear springs alone
// (closed form below) and T = X / A beyond eta_x, X = sigma_H - sigma_b the excess, eta_x where
// it turns positive, the springs carry max(sigma_b, sigma_H) on first loading. The exact G steps
// up at eta_x (by 2 eta_x X'(eta_x) / A; the stress only kinks there), which no particle can
// settle on; G ramps linearly instead over [0.95, 1.05] eta_x, centred so that the force missed
// above eta_x is the force added below it and T is exact again beyond the ramp (to O(w^2 G'); a
// ramp starting at eta_x would leave a lasting deficit, as T integrates G). G is calibrated on the
// static envelope; above max_stress (the Hugoniot's measured range) it goes on at its last tangent.
// The stable time step sees the uniaxial tangent modulus over the elastic one at max_stress
// (tangent_ratio(); sigma_H is convex, so that is the largest).
// The tri-linear part keeps its damage and plasticity; G is elastic: loading and unloading follow
// G(e), its energy int_0^e G is stored, and nothing it does is dissipated.
#pragma once

#include "workbench/physics/hugoniot.hpp"

#include <vector>

namespace sb {

/// The seed's tri-linear hydro-compressive envelope (Eq. 10) in strain units.
struct TriLinearStrains {
  double c1 = 0, c2 = 0, b1 = 0, b2 = 0; // yield compressions (strain) and slopes after them
};

/// Lame constants (Pa) from Young's modulus and Poisson's ratio.
struct LameConstants {
  double lambda = 0, mu = 0;
  static LameConstants from_young(double E, double nu) {
    return {E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))};
  }
};

/// Normal (A) and shear (B) spring constants of the isotropic spring bundle with these Lame
/// constants (Pa): lambda = (A - B) / 15, mu = A / 15 + B / 10.
struct BundleConstants {
  double A = 0, B = 0;
  static BundleConstants from_lame(double lambda, double mu) {
    return {9.0 * lambda + 6.0 * mu, 6.0 * (mu - lambda)};
  }
  static BundleConstants from_young(double E, double nu) {
    const auto l = LameConstants::from_young(E, nu);
    return from_lame(l.lambda, l.mu);
  }
};

/// A function tabulated at start + i step (i = 0..n), read by linear interpolation, 0 before start
/// and continued at its last slope after the table; integral() is the exact integral of that
/// interpolant from start (so a force read from value() is the derivative of the energy).
struct TabulatedCurve {
  double start = 0, step = 1, end_slope = 0;
  std::vector<double> values, integrals;

  TabulatedCurve() = default;
  template <class F> TabulatedCurve(double start, double end, std::size_t n, F f);
  double end() const { return start + step * double(values.size() - 1); }
  double value(double x) const {
    if (!(x > start)) return 0.0;
    const double u = (x - start) / step;
    const std::size_t n = values.size() - 1;
    if (u >= double(n)) return values.back() + end_slope * (x - end());
    const std::size_t i = static_cast<std::size_t>(u);
    return values[i] + (u - double(i)) * (values[i + 1] - values[i]);
  }
  double integral(double x) const {
    if (!(x > start)) return 0.0;
    const double u = (x - start) / step;
    const std::size_t n = values.size() - 1;
    if (u >= double(n)) {
      const double y = x - end();
      return integrals.back() + values.back() * y + 0.5 * end_slope * y * y;
    }
    const std::size_t i = static_cast<std::size_t>(u);
    const double t = u - double(i);
    return integrals[i] + step * t * (values[i] + 0.5 * t * (values[i + 1] - values[i]));
  }
};

template <class F>
TabulatedCurve::TabulatedCurve(double a, double b, std::size_t n, F f)
    : start(a), step((b - a) / double(n)), values(n + 1), integrals(n + 1, 0.0) {
  for (std::size_t i = 0; i <= n; ++i)
    values[i] = f(a + double(i) * step);
  for (std::size_t i = 0; i < n; ++i)
    integrals[i + 1] = integrals[i] + 0.5 * step * (values[i] + values[i + 1]);
  end_slope = (values[n] - values[n - 1]) / step;
}

/// Uniaxial-strain stress (Pa, compression > 0) of the isotropic bundle of tri-linear normal
/// springs and shear springs at compression eta (header comment): what a body's hydro springs
/// carry without the stiffening. Where B < 0 the shear term is gone beyond the first yield.
double bundle_uniaxial_stress(const BundleConstants& bundle, const TriLinearStrains& tri,
                              double eta);

/// The most that bundle carries in uniaxial strain, Pa, where its curve goes flat (beta_c2 = 0,
/// or no u_c2 and beta_c1 = 0, and no positive shear springs); +infinity where it keeps rising.
double bundle_uniaxial_cap(const BundleConstants& bundle, const TriLinearStrains& tri);

class HugoniotStiffening {
public:
  /// Throws InputError (naming `where`) when the Hugoniot never rises above the springs' own
  /// curve below max_stress, or for a Hugoniot or envelope it cannot calibrate on.
  HugoniotStiffening(const LinearHugoniot& hugoniot, BundleConstants bundle, TriLinearStrains tri,
                     double max_stress, const char* where);

  /// G(e), strain units, at compression strain e (0 for e <= onset()).
  double force(double e) const { return force_.value(e); }
  /// int_0^e G, strain units squared (the spring's energy over k l^2).
  double energy(double e) const { return force_.integral(e); }
  /// The same excess as a pressure (Pa) at volumetric compression eta = -tr(eps): the Hugoniot's
  /// stress above the springs' own uniaxial curve, max(0, sigma_H - sigma_b), and its energy
  /// density int_0^eta (J/m^3). Added to a bundle's pressure it makes the bundle carry
  /// max(sigma_b, sigma_H) in uniaxial strain (the continuum's rock laws, continuum/law_rock.hpp).
  double pressure(double eta) const { return pressure_.value(eta); }
  double pressure_energy(double eta) const { return pressure_.integral(eta); }
  /// The lattice's stable-step factor: the uniaxial tangent modulus at end() over the elastic
  /// one (sigma_H is convex: its largest), >= 1. A modal estimate for a random isotropic lattice,
  /// not a bound on one spring: a spring along the compression reaches 1 + G'(end) (15.4 for
  /// marble at 12 GPa), but a particle's bonds spread over directions (row tangents 3.2-4.0).
  double tangent_ratio() const { return tangent_ratio_; }
  /// The continuum's: its largest tangent modulus over the elastic M, 1 + dP/deta(end) / M (an
  /// elastic unloading of an intact point at end() stiffens by all of dP').
  double pressure_tangent_ratio() const { return pressure_tangent_ratio_; }
  double onset() const { return force_.start; } // where G starts: the ramp's foot, 0.95 eta_x
  double crossing() const { return crossing_; } // eta_x, where sigma_H overtakes sigma_b
  double end() const { return end_; }           // compression of max_stress on the Hugoniot

  /// Uniaxial-strain stress of the isotropic bundle without G: sigma_b above (Pa, compression > 0).
  double springs_uniaxial_stress(double eta) const;

private:
  double excess(double eta) const;       // X(eta) = sigma_H - sigma_b, Pa
  double excess_slope(double eta) const; // X'(eta), Pa
  double closed_form_force(double e) const;

  LinearHugoniot hugoniot_;
  BundleConstants bundle_;
  TriLinearStrains tri_;
  double crossing_ = 0, end_ = 0, tangent_ratio_ = 1, pressure_tangent_ratio_ = 1;
  TabulatedCurve force_, pressure_;
};

} // namespace sb
