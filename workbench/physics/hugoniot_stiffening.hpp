// The Hugoniot stiffening of the hydro-compressive springs (issue 12, item 5): an extra,
// reversible compressive force G(e) on every normal spring, in strain units (force / (k l) at
// compression strain e = c / l), chosen so that an isotropic set of springs with the seed's
// tri-linear envelope plus G follows a material's shock Hugoniot in uniaxial strain.
//
// Under uniaxial strain eta along z a spring along n sees the compression e = eta n_z^2; with A
// the normal springs' constant and B the shear springs' of the spring bundle (the continuum image
// of the lattice, continuum/spring_bundle.hpp: A = 9 lambda + 6 mu, B = 6 (mu - lambda)) the
// stress is
//   sigma_zz(eta) = A <n_z^2 f(eta n_z^2)> + 2 B / 15 eta,   <.> over the sphere = int_0^1 . dmu.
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

/// Normal (A) and shear (B) spring constants of the isotropic spring bundle with these Lame
/// constants (Pa): lambda = (A - B) / 15, mu = A / 15 + B / 10.
struct BundleConstants {
  double A = 0, B = 0;
  static BundleConstants from_lame(double lambda, double mu) {
    return {9.0 * lambda + 6.0 * mu, 6.0 * (mu - lambda)};
  }
  static BundleConstants from_young(double E, double nu) {
    const double mu = E / (2.0 * (1.0 + nu));
    return from_lame(2.0 * mu * nu / (1.0 - 2.0 * nu), mu);
  }
};

class HugoniotStiffening {
public:
  /// Throws InputError (naming `where`) when the Hugoniot never rises above the springs' own
  /// curve below max_stress, or for a Hugoniot or envelope it cannot calibrate on.
  HugoniotStiffening(const LinearHugoniot& hugoniot, BundleConstants bundle, TriLinearStrains tri,
                     double max_stress, const char* where);

  /// G(e), strain units, at compression strain e (0 for e <= onset()).
  double force(double e) const {
    if (!(e > onset_)) return 0.0;
    const double x = (e - onset_) / step_;
    if (x >= double(n_)) return g_.back() + end_slope_ * (e - end_);
    const std::size_t i = static_cast<std::size_t>(x);
    const double t = x - double(i);
    return g_[i] + t * (g_[i + 1] - g_[i]);
  }
  /// int_0^e G, strain units squared (the spring's energy over k l^2).
  double energy(double e) const {
    if (!(e > onset_)) return 0.0;
    const double x = (e - onset_) / step_;
    if (x >= double(n_)) {
      const double y = e - end_;
      return phi_.back() + g_.back() * y + 0.5 * end_slope_ * y * y;
    }
    const std::size_t i = static_cast<std::size_t>(x);
    const double t = x - double(i);
    return phi_[i] + step_ * t * (g_[i] + 0.5 * t * (g_[i + 1] - g_[i]));
  }
  /// Largest uniaxial tangent modulus of the stiffened springs over the elastic one, >= 1.
  double tangent_ratio() const { return tangent_ratio_; }
  double onset() const { return onset_; } // where G starts: the ramp's foot, 0.95 eta_x
  double end() const { return end_; }     // compression of max_stress on the Hugoniot

  /// Uniaxial-strain stress of the isotropic bundle without G: sigma_b above (Pa, compression > 0).
  double springs_uniaxial_stress(double eta) const;
  /// The same with G: max(sigma_b, sigma_H) up to end() (Pa).
  double stiffened_uniaxial_stress(double eta) const;
  const LinearHugoniot& hugoniot() const { return hugoniot_; }

private:
  double excess(double eta) const;       // X(eta) = sigma_H - sigma_b, Pa
  double excess_slope(double eta) const; // X'(eta), Pa
  double closed_form_force(double e) const;

  LinearHugoniot hugoniot_;
  BundleConstants bundle_;
  TriLinearStrains tri_;
  double onset_ = 0, end_ = 0, step_ = 0, end_slope_ = 0, tangent_ratio_ = 1;
  std::size_t n_ = 0;
  std::vector<double> g_, phi_; // G and int G at onset_ + i step_, i = 0..n_
};

} // namespace sb
