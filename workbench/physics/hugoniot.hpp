// The linear Us-up shock Hugoniot of a material initially at rest and unstressed, Us = C0 + s up,
// also written in the compression eta = 1 - rho0/rho (up = eta Us, so Us = C0 / (1 - s eta)):
// the stress behind a steady shock is
//   sigma_H = rho0 Us up = rho0 C0^2 eta / (1 - s eta)^2.
// The one home of that formula: the impedance matches (reference/impedance.hpp), the continuum's
// EOS (law_eos_j2.hpp), the elastic-plastic shock match (reference/elastic_plastic_match.cpp) and
// the hydro springs' Hugoniot stiffening (hugoniot_stiffening.hpp) read it from here.
#pragma once

#include <cmath>
#include <limits>

namespace sb {

struct LinearHugoniot {
  double rho0 = 0; // kg/m^3
  double C0 = 0;   // bulk sound speed intercept, m/s
  double s = 0;    // slope, -

  double shock_speed(double up) const { return C0 + s * up; }
  double stress(double up) const { return rho0 * (C0 + s * up) * up; }

  /// sigma_H at compression eta (Pa).
  double stress_at_compression(double eta) const {
    const double d = 1.0 - s * eta;
    return rho0 * C0 * C0 * eta / (d * d);
  }
  /// d sigma_H / d eta (Pa).
  double slope_at_compression(double eta) const {
    const double d = 1.0 - s * eta;
    return rho0 * C0 * C0 * (1.0 + s * eta) / (d * d * d);
  }
  /// The compression at which sigma_H = sigma (the smaller root of sigma (1 - s eta)^2 = K eta).
  double compression_at_stress(double sigma) const {
    const double K = rho0 * C0 * C0;
    if (!(s > 0)) return sigma / K;
    const double b = 2.0 * sigma * s + K;
    return 2.0 * sigma / (b + std::sqrt(b * b - 4.0 * sigma * sigma * s * s));
  }
  /// The compression a linear fit is used to: s eta < 0.9 (beyond, sigma_H runs to infinity at
  /// s eta = 1).
  double max_compression() const { return s > 0 ? 0.9 / s : 0.9; }
};

} // namespace sb
