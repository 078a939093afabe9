// The elastic-plastic shock impedance match: the exact uniaxial-strain reference of a plate
// impact where the bodies carry an equation of state and a J2 strength (continuum law eos_j2).
//
// Material (the eos_j2 law's, in uniaxial strain with compression eta = 1 - rho0/rho):
//   longitudinal stress (compression > 0)
//     sigma(eta) = P_H(eta) + 4/3 G eta         eta <= eta_Y = Y / (2 G)   (elastic)
//     sigma(eta) = P_H(eta) + 2/3 Y             eta >  eta_Y                (yielded: the
//                                                 deviator held on the J2 surface)
//   with P_H(eta) = rho0 C0^2 eta / (1 - s eta)^2, the Hugoniot of the card's Us = C0 + s up.
// (The law's pressure follows the Mie-Grüneisen EOS with the work done on it; on a shock it is
// the Hugoniot's to within Gamma0 times the plastic and precursor work, ~0.2 % at a few GPa.)
//
// Waves (Lagrangian, jump conditions d_sigma = rho0 U d_u, d_u = U d_eta):
//   - below the Hugoniot elastic limit sigma_Y = sigma(eta_Y): one elastic wave, u = sqrt(sigma
//     eta / rho0);
//   - above it: an elastic precursor to (eta_Y, sigma_Y, u_Y) at U_e = sqrt(sigma_Y / (rho0
//     eta_Y)), then the plastic shock at U_p = sqrt((sigma - sigma_Y) / (rho0 (eta - eta_Y))),
//     u = u_Y + (eta - eta_Y) U_p;
//   - where U_p >= U_e the plastic shock overtakes its precursor: one shock from rest.
// A body without [eos] is acoustic (C0 = c_L, s = 0, no yield): the match is then the elastic
// one. A rock law that follows the card's Hugoniot (lattice.hugoniot_stress, `springs` set) loads
// along sigma(eta) = max(sigma_b(eta), P_H(eta)), sigma_b its springs' own uniaxial curve
// (workbench/physics/hugoniot_stiffening.hpp), with no yield offset: its Hugoniot is the card's
// stress Hugoniot, and one shock from rest reaches it where U >= c_L (elastic_plastic_reference
// checks that; slower, the springs' yield spreads a precursor ramp ahead, not traced here). The
// flyer's curve is the same with the particle velocity counted from the flyer's, and the contact
// state is where the two curves cross (bisection on the particle velocity).
#pragma once

#include "workbench/physics/hugoniot_stiffening.hpp"

#include <memory>
#include <string>

namespace sb {

struct ElasticPlasticMaterial {
  double rho0 = 0, C0 = 0, s = 0;
  double shear_modulus = 0; // G, Pa (0: no deviatoric stiffness)
  double yield = 0;         // Y, Pa (0 with G = 0: a fluid or an acoustic body)
  /// A rock following the Hugoniot (header comment): its springs' curve, and their uniaxial
  /// modulus M (Pa, the release bound); null for an eos_j2 or acoustic body.
  std::shared_ptr<const HugoniotStiffening> springs;
  double springs_modulus = 0;
  double eta_yield() const;        // Y / (2 G); 0 without strength
  double stress(double eta) const; // sigma(eta), Pa
  double hugoniot_pressure(double eta) const;
  /// Lagrangian speed of a small release from the state at eta (unloading is elastic):
  /// sqrt((P_H'(eta) + 4/3 G) / rho0), m/s; for a rock sqrt((P_H'(eta) + M) / rho0), a bound
  /// (its damaged springs unload softer than M, the Hugoniot's excess along its own slope).
  double release_speed(double eta) const;
};

/// The state behind the waves one material carries at contact-face particle velocity u (lab
/// velocity jump from rest).
struct TwoWaveState {
  double u = 0, eta = 0, stress = 0;
  bool two_waves = false;      // an elastic precursor runs ahead of the plastic shock
  double precursor_stress = 0; // sigma_Y when two_waves, else = stress
  double precursor_speed = 0;  // U_e (Lagrangian), m/s; = the one wave's speed otherwise
  double shock_speed = 0;      // U_p (Lagrangian), m/s; = precursor_speed for one wave
};

/// The state of `m` reached by a particle-velocity jump u >= 0 from rest.
TwoWaveState two_wave_state(const ElasticPlasticMaterial& m, double u);

struct ElasticPlasticImpact {
  TwoWaveState target;         // waves into the struck body
  TwoWaveState flyer;          // waves back into the flyer (its velocity jump is v - u)
  double contact_velocity = 0; // u, lab, m/s
};

/// Flyer at velocity v > 0 onto the target at rest. Throws InputError when the curves do not
/// cross below the materials' compression limit (s eta < 0.9).
ElasticPlasticImpact elastic_plastic_impact(const ElasticPlasticMaterial& flyer,
                                            const ElasticPlasticMaterial& target, double v);

} // namespace sb
