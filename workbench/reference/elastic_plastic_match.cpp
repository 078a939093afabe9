#include "workbench/reference/elastic_plastic_match.hpp"

#include "workbench/base/error.hpp"
#include "workbench/physics/hugoniot.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace sb {
namespace {

// Largest compression the linear Hugoniot is used to (the eos_j2 law stops there too).
double eta_limit(const ElasticPlasticMaterial& m) {
  return LinearHugoniot{m.rho0, m.C0, m.s}.max_compression();
}

// Bisection of a monotone increasing f on [lo, hi] for f = 0 (f(lo) <= 0 <= f(hi)).
template <class F> double bisect(F f, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Particle velocity behind the wave(s) at compression eta (header comment).
double velocity_at(const ElasticPlasticMaterial& m, double eta, TwoWaveState* out = nullptr) {
  const double sigma = m.stress(eta), ey = m.eta_yield();
  TwoWaveState st;
  st.eta = eta;
  st.stress = sigma;
  const auto one_wave = [&] {
    st.u = eta > 0 ? std::sqrt(sigma * eta / m.rho0) : 0.0;
    st.precursor_stress = sigma;
    st.precursor_speed = st.shock_speed =
        eta > 0 ? std::sqrt(sigma / (m.rho0 * eta)) : m.release_speed(0.0);
  };
  if (eta <= ey || ey <= 0) {
    one_wave();
  } else {
    const double sy = m.stress(ey), Ue = std::sqrt(sy / (m.rho0 * ey));
    const double Up = std::sqrt((sigma - sy) / (m.rho0 * (eta - ey)));
    if (Up >= Ue) {
      one_wave();
    } else {
      st.two_waves = true;
      st.precursor_stress = sy;
      st.precursor_speed = Ue;
      st.shock_speed = Up;
      st.u = ey * Ue + (eta - ey) * Up;
    }
  }
  if (out) *out = st;
  return st.u;
}

} // namespace

double ElasticPlasticMaterial::eta_yield() const {
  return shear_modulus > 0 && yield > 0 ? yield / (2.0 * shear_modulus) : 0.0;
}

double ElasticPlasticMaterial::hugoniot_pressure(double eta) const {
  return LinearHugoniot{rho0, C0, s}.stress_at_compression(eta);
}

double ElasticPlasticMaterial::stress(double eta) const {
  if (springs) return std::max(springs->springs_uniaxial_stress(eta), hugoniot_pressure(eta));
  const double ey = eta_yield();
  const double dev = ey > 0 && eta > ey ? 2.0 / 3.0 * yield : 4.0 / 3.0 * shear_modulus * eta;
  return hugoniot_pressure(eta) + dev;
}

double ElasticPlasticMaterial::release_speed(double eta) const {
  const double dP = LinearHugoniot{rho0, C0, s}.slope_at_compression(eta);
  if (springs) return std::sqrt((dP + springs_modulus) / rho0);
  return std::sqrt((dP + 4.0 / 3.0 * shear_modulus) / rho0);
}

TwoWaveState two_wave_state(const ElasticPlasticMaterial& m, double u) {
  const double hi = eta_limit(m);
  if (u > velocity_at(m, hi))
    throw InputError(fmt::format("elastic-plastic match: a particle velocity of {:.1f} m/s "
                                 "compresses the material beyond its Hugoniot's range (s eta >= "
                                 "0.9)",
                                 u));
  const double eta = bisect([&](double e) { return velocity_at(m, e) - u; }, 0.0, hi);
  TwoWaveState st;
  velocity_at(m, eta, &st);
  return st;
}

ElasticPlasticImpact elastic_plastic_impact(const ElasticPlasticMaterial& flyer,
                                            const ElasticPlasticMaterial& target, double v) {
  if (!(v > 0)) throw InputError(fmt::format("elastic-plastic match: impact velocity {} m/s", v));
  // sigma_target(u) rises and sigma_flyer(v - u) falls with u: one crossing in (0, v).
  const auto f = [&](double u) {
    return two_wave_state(target, u).stress - two_wave_state(flyer, v - u).stress;
  };
  ElasticPlasticImpact r;
  r.contact_velocity = bisect(f, 0.0, v);
  r.target = two_wave_state(target, r.contact_velocity);
  r.flyer = two_wave_state(flyer, v - r.contact_velocity);
  return r;
}

} // namespace sb
