#include "workbench/reference/impedance.hpp"

#include "workbench/base/error.hpp"

#include <cmath>
#include <string>

namespace sb {
namespace {

void require_positive(double value, const char* what, const char* function) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(std::string(function) + ": " + what + " = " + std::to_string(value) +
                     ", expected a finite value > 0");
}

void require_non_negative(double value, const char* what, const char* function) {
  if (!(value >= 0) || !std::isfinite(value))
    throw InputError(std::string(function) + ": " + what + " = " + std::to_string(value) +
                     ", expected a finite value >= 0");
}

void check_hugoniot(const LinearHugoniot& h, const char* function) {
  require_positive(h.rho0, "rho0", function);
  require_positive(h.C0, "C0", function);
  require_non_negative(h.s, "s", function);
}

} // namespace

double acoustic_impedance(double density, double longitudinal_speed) {
  require_positive(density, "density", "acoustic_impedance");
  require_positive(longitudinal_speed, "longitudinal wave speed", "acoustic_impedance");
  return density * longitudinal_speed;
}

double stress_transmission_coefficient(double z_from, double z_into) {
  require_positive(z_from, "z_from", "stress_transmission_coefficient");
  require_non_negative(z_into, "z_into", "stress_transmission_coefficient");
  return 2.0 * z_into / (z_from + z_into);
}

double stress_reflection_coefficient(double z_from, double z_into) {
  require_positive(z_from, "z_from", "stress_reflection_coefficient");
  require_non_negative(z_into, "z_into", "stress_reflection_coefficient");
  return (z_into - z_from) / (z_from + z_into);
}

ElasticImpact elastic_impact(double z_flyer, double z_target, double v) {
  require_positive(z_flyer, "z_flyer", "elastic_impact");
  require_positive(z_target, "z_target", "elastic_impact");
  require_positive(v, "impact velocity", "elastic_impact");
  ElasticImpact r;
  r.stress = v * z_flyer * z_target / (z_flyer + z_target);
  r.particle_velocity = v * z_flyer / (z_flyer + z_target);
  return r;
}

LinearHugoniot elastic_hugoniot(double density, double longitudinal_speed) {
  require_positive(density, "density", "elastic_hugoniot");
  require_positive(longitudinal_speed, "longitudinal wave speed", "elastic_hugoniot");
  return LinearHugoniot{density, longitudinal_speed, 0.0};
}

ShockMatch shock_impedance_match(const LinearHugoniot& flyer, const LinearHugoniot& target,
                                 double v) {
  check_hugoniot(flyer, "shock_impedance_match (flyer)");
  check_hugoniot(target, "shock_impedance_match (target)");
  require_positive(v, "impact velocity", "shock_impedance_match");
  const double r1 = flyer.rho0, c1 = flyer.C0, s1 = flyer.s;
  const double r2 = target.rho0, c2 = target.C0, s2 = target.s;
  // f(u) = rho1 (C1 + s1 (v-u)) (v-u) - rho2 (C2 + s2 u) u = a u^2 + b u + c, with f(0) = c > 0
  // and f(v) < 0, so exactly one root lies in (0, v) and the discriminant is positive.
  const double a = r1 * s1 - r2 * s2;
  const double b = -(2.0 * r1 * s1 * v + r1 * c1 + r2 * c2);
  const double c = r1 * v * (c1 + s1 * v);
  const double disc = b * b - 4.0 * a * c;
  const double u = 2.0 * c / (-b + std::sqrt(disc > 0 ? disc : 0.0));
  ShockMatch m;
  m.up = u;
  m.Us = target.shock_speed(u);
  m.stress = target.stress(u);
  m.up_back = v - u;
  m.Us_back = flyer.shock_speed(v - u);
  return m;
}

ShockMatch transmit_shock(const LinearHugoniot& from, const LinearHugoniot& into,
                          double up_incident) {
  require_positive(up_incident, "incident particle velocity", "transmit_shock");
  return shock_impedance_match(from, into, 2.0 * up_incident);
}

} // namespace sb
