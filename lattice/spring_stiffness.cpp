#include "lattice/spring_stiffness.hpp"

#include "workbench/base/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {

SpringStiffness spring_stiffness(double E, double nu, double alpha) {
  if (!(E > 0) || !(nu > -1.0) || !(nu < 0.5) || !(alpha > 0))
    throw InputError(fmt::format(
        "lattice spring stiffness: need E > 0, -1 < nu < 0.5, alpha > 0 (got E = {} Pa, "
        "nu = {}, alpha = {} 1/m)",
        E, nu, alpha));
  SpringStiffness k;
  k.kn = 3.0 * E / (alpha * (1.0 - 2.0 * nu));
  k.ks = 3.0 * (1.0 - 4.0 * nu) * E / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu));
  return k;
}

double lattice_coefficient(double sum_length_squared, double volume) {
  if (!(volume > 0))
    throw InputError(fmt::format("lattice coefficient: volume must be > 0 (got {} m^3)", volume));
  return sum_length_squared / volume;
}

IsotropicConstants isotropic_constants(double kn, double ks, double alpha) {
  IsotropicConstants c;
  c.lambda = alpha * (kn - ks) / 15.0;
  c.mu = alpha * (2.0 * kn + 3.0 * ks) / 30.0;
  c.E = c.mu * (3.0 * c.lambda + 2.0 * c.mu) / (c.lambda + c.mu);
  c.nu = c.lambda / (2.0 * (c.lambda + c.mu));
  return c;
}

} // namespace sb::lattice
