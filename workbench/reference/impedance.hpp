// Impedance matching for plate impact: the closed-form references of "accurate".
//
// Elastic part (uniaxial strain, linear acoustics): a plane wave in a material of impedance
// Z = rho c_L carries a stress jump d_sigma and a particle-velocity jump d_u with
// d_sigma = +Z d_u for a wave running toward +z and d_sigma = -Z d_u toward -z (compression
// positive). Continuity of stress and velocity at a bonded interface gives the transmission and
// reflection coefficients below; a free surface is an "interface" with Z = 0.
//
// Shock part: linear Us-up Hugoniots, sigma = rho0 Us up with Us = C0 + s up, matched at the
// contact face (equal stress, equal particle velocity).
#pragma once

#include "workbench/physics/hugoniot.hpp"

namespace sb {

/// Acoustic (uniaxial-strain) impedance Z = rho c_L, Pa s/m. Throws InputError unless both > 0.
double acoustic_impedance(double density, double longitudinal_speed);

/// Stress transmission coefficient for a wave going from impedance z_from into z_into:
/// T = 2 z_into / (z_from + z_into). The transmitted stress jump is T times the incident one.
double stress_transmission_coefficient(double z_from, double z_into);

/// Stress reflection coefficient R = (z_into - z_from) / (z_from + z_into); R = -1 at a free
/// surface (z_into = 0). Note 1 + R = T: stress is continuous across the interface.
double stress_reflection_coefficient(double z_from, double z_into);

/// State at the contact face right after a flyer (impedance z_flyer, velocity v toward the
/// target) strikes a target at rest (z_target), both elastic.
struct ElasticImpact {
  double stress = 0; // sigma = v z_flyer z_target / (z_flyer + z_target), Pa
  double particle_velocity =
      0; // contact-face velocity, lab frame: v z_flyer / (z_flyer + z_target)
};
ElasticImpact elastic_impact(double z_flyer, double z_target, double v);

/// An elastic material as a Hugoniot: Us = c_L, s = 0 (the shock match then reduces to the
/// elastic one exactly).
LinearHugoniot elastic_hugoniot(double density, double longitudinal_speed);

/// State behind the shocks running away from the contact face.
struct ShockMatch {
  double up = 0;      // contact-face particle velocity, lab frame, m/s
  double Us = 0;      // shock speed into the struck material (which was at rest), m/s
  double stress = 0;  // sigma = rho0 Us up of the struck material, Pa
  double Us_back = 0; // speed of the wave sent back, relative to the unshocked material
                      // behind it (flyer: C1 + s1 (v - up)), m/s
  double up_back = 0; // particle-velocity jump across that back wave, m/s (> 0 means it
                      // slowed the material down: v - up for a flyer)
};

/// Flyer (Hugoniot `flyer`) at velocity v > 0 onto a target at rest. Solves
///   rho1 (C1 + s1 (v - u)) (v - u) = rho2 (C2 + s2 u) u
/// in closed form: (rho1 s1 - rho2 s2) u^2 - (2 rho1 s1 v + rho1 C1 + rho2 C2) u
///                 + rho1 v (C1 + s1 v) = 0,
/// taking the root in (0, v) as u = 2c / (-b + sqrt(b^2 - 4ac)), which stays well-conditioned
/// and continuous as a = rho1 s1 - rho2 s2 -> 0 (no special case needed).
ShockMatch shock_impedance_match(const LinearHugoniot& flyer, const LinearHugoniot& target,
                                 double v);

/// A shock of particle velocity `up_incident` running in material `from` reaches a bonded
/// interface with material `into` (at rest). Standard "mirrored Hugoniot" approximation: the
/// release (into a softer material) or reshock (into a stiffer one) path of `from` through its
/// shocked state (up_A, sigma_A) is taken as its Hugoniot mirrored about up_A,
///   sigma(u) = sigma_H,from(2 up_A - u),
/// which neglects the difference between isentrope / second-shock Hugoniot and the principal
/// Hugoniot (second order in the strain; exact for s = 0). That mirrored curve is the Hugoniot of a
/// flyer of material `from` at velocity 2 up_A, so this is shock_impedance_match(from, into,
/// 2 up_A). For s = 0 it gives exactly the elastic transmission coefficient. In the result,
/// Us_back / up_back describe the reflected wave in the mirrored frame (meaningful for reshock).
ShockMatch transmit_shock(const LinearHugoniot& from, const LinearHugoniot& into,
                          double up_incident);

} // namespace sb
