// Mie-Grüneisen equation of state on the linear Us-up Hugoniot, with J2 perfectly plastic
// deviatoric strength (copper and other metals).
//
//   compression       eta = 1 - rho0/rho = 1 - J,        J = det(I + grad u)
//   Hugoniot          P_H(eta) = rho0 C0^2 eta / (1 - s eta)^2       (from Us = C0 + s up)
//   Mie-Grüneisen     P = P_H (1 - Gamma0 eta / 2) + Gamma0 E,       E = rho0 e (J/m^3 of V0)
//   energy            E_{n+1} = E_n - 1/2 (P_n + P_{n+1}) (J_{n+1} - J_n) + dW_plastic + dW_q
//
// The trapezoidal energy update is solved exactly for P_{n+1} (it is linear in P). Taken in one
// jump from the reference state it is the Rankine-Hugoniot energy condition, so P = P_H exactly;
// taken in many small steps it follows the isentrope, which lies within O(eta^3) of the Hugoniot.
// The artificial viscosity's work (q dJ) heats the material, as the real shock would.
//
// Deviator: s = 2G (dev eps - eps_p), radial return to |s| <= sqrt(2/3) Y; the plastic work
// s : d(eps_p) = sqrt(2/3) Y |d(eps_p)| goes into E. G from the body's elastic set; Y is the
// card's strength.yield; C0, s, Gamma0 the card's [eos].
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/physics/hugoniot.hpp"

#include <cmath>
#include <limits>

namespace sb::continuum {

/// Pressure on the linear Us-up Hugoniot at compression eta = 1 - rho0/rho.
inline double hugoniot_pressure(double rho0, double C0, double s, double eta) {
  return sb::LinearHugoniot{rho0, C0, s}.stress_at_compression(eta);
}

struct EosJ2Law {
  static constexpr const char* name = "eos_j2";
  static constexpr const char* counterpart = ""; // no lattice law carries an EOS (issue 12)
  static void declare_card_keys(sb::Schema&) {}  // eos.* and strength.yield are the card's own
  struct State {
    Sym2 plastic_strain;       // deviatoric plastic strain
    double volume_ratio = 1.0; // J at the last committed step
    double pressure = 0.0;     // Pa at the last committed step
    double energy = 0.0;       // rho0 e, J/m^3
    double plastic_work = 0.0; // J/m^3, cumulative
    double viscous_heat = 0.0; // J/m^3, cumulative
  };
  static constexpr bool has_state = true;

  double rho0 = 0, C0 = 0, s = 0, gamma0 = 0;
  double shear_modulus = 0, yield = 0;
  double c_L = 0; // elastic longitudinal speed at the reference state (see wave_speed)

  static EosJ2Law from_body(const sb::Body& body, const LawContext&) {
    const auto& m = body.material;
    const std::string where = "body '" + body.name + "' (material '" + m.name + "'): ";
    if (!m.eos)
      throw sb::InputError(where + "continuum law 'eos_j2' needs an [eos] table (C0, s, gamma0)");
    if (!m.strength.yield)
      throw sb::InputError(where + "continuum law 'eos_j2' needs strength.yield (J2 flow stress)");
    if (!(m.density > 0) || !(m.eos->C0 > 0) || !(m.eos->s >= 0) || !(*m.strength.yield >= 0) ||
        !(body.elastic.E > 0) || !(body.elastic.nu > -1 && body.elastic.nu < 0.5))
      throw sb::InputError(where + "continuum law 'eos_j2' needs density > 0, C0 > 0, s >= 0, " +
                           "yield >= 0 and a valid elastic set");
    EosJ2Law law;
    law.rho0 = m.density;
    law.C0 = m.eos->C0;
    law.s = m.eos->s;
    law.gamma0 = m.eos->gamma0;
    law.shear_modulus = Lame::from(body.elastic.E, body.elastic.nu).mu;
    law.yield = *m.strength.yield;
    law.c_L = std::sqrt(law.C0 * law.C0 + 4.0 * law.shear_modulus / (3.0 * law.rho0));
    return law;
  }

  double density() const { return rho0; }
  /// Elastic longitudinal speed at the reference state: (rho0 C0^2 + 4/3 G) / rho0.
  double wave_speed() const { return c_L; }
  double tangent_ratio() const { return 1.0; } // the shock viscosity carries the compression

  Sym2 stress(const Tensor2& grad_u, const State& old, State& updated,
              const PointStep& step) const {
    const Sym2 eps = small_strain(grad_u);
    // Deviator by radial return.
    const Sym2 trial = 2.0 * shear_modulus * (dealii::deviator(eps) - old.plastic_strain);
    const double norm = trial.norm(), radius = std::sqrt(2.0 / 3.0) * yield;
    Sym2 dev = trial;
    double plastic_work = 0;
    updated.plastic_strain = old.plastic_strain;
    if (norm > radius) {
      const double dgamma = (norm - radius) / (2.0 * shear_modulus);
      const Sym2 n = trial / norm;
      dev = radius * n;
      updated.plastic_strain += dgamma * n;
      plastic_work = radius * dgamma;
    }
    // Pressure from the Mie-Grüneisen EOS with the trapezoidal energy update.
    const double J = volume_ratio(grad_u), eta = 1.0 - J, dJ = J - old.volume_ratio;
    if (!(eta < sb::LinearHugoniot{rho0, C0, s}.max_compression())) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      updated.pressure = nan; // over-compressed beyond the Hugoniot's range: report as unstable
      return Sym2() * nan;
    }
    const double viscous_heat = dJ < 0 ? -step.viscous_pressure * dJ : 0.0;
    const double a = hugoniot_pressure(rho0, C0, s, eta) * (1.0 - 0.5 * gamma0 * eta);
    const double e_known = old.energy + plastic_work + viscous_heat - 0.5 * old.pressure * dJ;
    const double P = (a + gamma0 * e_known) / (1.0 + 0.5 * gamma0 * dJ);
    updated.volume_ratio = J;
    updated.pressure = P;
    updated.energy = e_known - 0.5 * P * dJ;
    updated.plastic_work = old.plastic_work + plastic_work;
    updated.viscous_heat = old.viscous_heat + viscous_heat;
    return dev - P * dealii::unit_symmetric_tensor<3>();
  }

  LawEnergy energy(const Tensor2& grad_u, const State& st) const {
    const Sym2 dev =
        2.0 * shear_modulus * (dealii::deviator(small_strain(grad_u)) - st.plastic_strain);
    const double shear = (dev * dev) / (4.0 * shear_modulus);
    return {shear + st.energy - st.plastic_work - st.viscous_heat, st.plastic_work};
  }
  double damage(const State&) const { return 0.0; }
};

} // namespace sb::continuum
