// What every constitutive law of the continuum sees at one quadrature point, and the small tensor
// helpers they share. Laws work in plain double (deal.II's VectorizedArray<double> has width 1 in
// Debian's build, so there is nothing to gain from vectorised laws); the operators unpack lanes.
//
// A law is a small struct with
//   static constexpr const char* name;            // the case-file tag (continuum_law = "...")
//   static constexpr const char* counterpart;     // the lattice law of the same physics, or ""
//   static void declare_card_keys(sb::Schema&);   // the card keys it reads (law_catalog.hpp)
//   struct State { ... };                          // per-quadrature-point history (may be empty)
//   static constexpr bool has_state;
//   static Law from_body(const sb::Body&, const LawContext&);  // card -> parameters, InputError
//   double density() const; double wave_speed() const;        // rho0, elastic c_L (for dt, q)
//   double tangent_ratio() const;  // largest tangent modulus over the elastic (dt: / sqrt of it)
//   Sym2 stress(const Tensor2& grad_u, const State& old, State& updated, const PointStep&) const;
//   LawEnergy energy(const Tensor2& grad_u, const State&) const; // stored and dissipated, J/m^3
//   double damage(const State&) const;                          // 0..1, for output
// and registers itself in law_registry.hpp. Small strain throughout: eps = sym(grad u); the
// volume ratio J = det(I + grad u) is used where an EOS needs a finite compression.
#pragma once

#include "workbench/base/error.hpp"
#include "workbench/input/dlsm_card_keys.hpp"
#include "workbench/input/parameters.hpp"
#include "workbench/input/scene.hpp"

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <limits>
#include <string>

namespace sb::continuum {

using Tensor2 = dealii::Tensor<2, 3, double>;
using Sym2 = dealii::SymmetricTensor<2, 3, double>;

/// Time and rate information a law may need (rate laws, energy updates).
struct PointStep {
  double time = 0;             // s, time of the state being computed
  double dt = 0;               // s
  double viscous_pressure = 0; // Pa, artificial bulk viscosity q at this point (>= 0)
};

/// Energy densities at one point, J/m^3 of reference volume.
struct LawEnergy {
  double stored = 0;     // recoverable (elastic) energy
  double dissipated = 0; // plastic work, damage dissipation (cumulative)
};

/// Settings a law may need beyond its body's card.
struct LawContext {
  double lattice_reference_length = 1e-3; // m: bond length the card's raw lattice u* refer to
};

/// The context of a scene's continuum laws: the card's raw lattice deformations (u_c1, u_n*, ...)
/// over continuum.bond_length are the strains the counterpart laws yield at (by default the
/// lattice's mean bond length, so that they yield at the strain the lattice does).
inline LawContext law_context(const sb::Scene& scene) {
  return {scene.continuum.bond_length};
}

/// The break strains of the brittle and rock laws (the lattice's Eq. 2 and 4 as strains): the
/// card's raw lattice.un_star / us_star over the bond length l, else strength.tensile / shear
/// over E (the lattice maps strengths the same way, u* = sigma l / E), else never.
struct BreakStrains {
  double tensile = std::numeric_limits<double>::infinity();
  double shear = std::numeric_limits<double>::infinity();
};
inline BreakStrains break_strains(const sb::Body& body, double l) {
  const auto& m = body.material;
  const double E = body.elastic.E;
  BreakStrains b;
  if (const auto u = m.law_constant("lattice.un_star"))
    b.tensile = *u / l;
  else if (m.strength.tensile)
    b.tensile = *m.strength.tensile / E;
  if (const auto u = m.law_constant("lattice.us_star"))
    b.shear = *u / l;
  else if (m.strength.shear)
    b.shear = *m.strength.shear / E;
  return b;
}

/// Lamé parameters from Young's modulus and Poisson's ratio.
struct Lame {
  double lambda = 0;
  double mu = 0;
  static Lame from(double E, double nu) {
    const auto l = sb::LameConstants::from_young(E, nu);
    return {l.lambda, l.mu};
  }
  double constrained() const { return lambda + 2.0 * mu; } // P-wave modulus M
};

// The two routines below run at every quadrature point of every step: they are written out
// component by component (raw entries 0..5 of a symmetric tensor are xx, yy, zz, xy, xz, yz),
// which the compiler turns into straight-line code without temporaries.

/// Isotropic Hooke's law sigma = lambda tr(eps) I + 2 mu eps.
inline Sym2 hooke(const Lame& m, const Sym2& eps) {
  Sym2 s;
  const double lt =
      m.lambda * (eps.access_raw_entry(0) + eps.access_raw_entry(1) + eps.access_raw_entry(2));
  for (unsigned int k = 0; k < 3; ++k)
    s.access_raw_entry(k) = lt + 2.0 * m.mu * eps.access_raw_entry(k);
  for (unsigned int k = 3; k < 6; ++k)
    s.access_raw_entry(k) = 2.0 * m.mu * eps.access_raw_entry(k);
  return s;
}

/// eps = sym(grad u).
inline Sym2 small_strain(const Tensor2& g) {
  Sym2 e;
  e.access_raw_entry(0) = g[0][0];
  e.access_raw_entry(1) = g[1][1];
  e.access_raw_entry(2) = g[2][2];
  e.access_raw_entry(3) = 0.5 * (g[0][1] + g[1][0]);
  e.access_raw_entry(4) = 0.5 * (g[0][2] + g[2][0]);
  e.access_raw_entry(5) = 0.5 * (g[1][2] + g[2][1]);
  return e;
}

/// J = det(F), F = I + grad u: the exact volume ratio V/V0 = rho0/rho.
inline double volume_ratio(const Tensor2& grad_u) {
  Tensor2 F = grad_u;
  for (unsigned int d = 0; d < 3; ++d)
    F[d][d] += 1.0;
  return dealii::determinant(F);
}

/// Stored energy density 1/2 sigma : eps of Hooke's law, J/m^3.
inline double elastic_energy(const Lame& m, const Sym2& eps) {
  return 0.5 * (hooke(m, eps) * eps);
}

/// The isotropic elastic part the elastic and rock laws share: Lame constants from the body's
/// elastic set and the card's density. `law` names the law in the error.
struct IsotropicElastic {
  Lame lame;
  double rho0 = 0;
  double c_L = 0; // sqrt(M / rho0), kept: the shock viscosity asks for it at every point

  static IsotropicElastic from(const sb::Body& body, const std::string& law) {
    const double E = body.elastic.E, nu = body.elastic.nu, rho = body.material.density;
    if (!(E > 0) || !(nu > -1 && nu < 0.5) || !(rho > 0))
      throw sb::InputError("body '" + body.name + "': continuum law '" + law +
                           "' needs E > 0, -1 < nu < 0.5 and density > 0 (elastic set '" +
                           body.elastic_set + "' of material '" + body.material.name + "')");
    const Lame lame = Lame::from(E, nu);
    return {lame, rho, std::sqrt(lame.constrained() / rho)};
  }
  double density() const { return rho0; }
  double wave_speed() const { return c_L; }
  double tangent_ratio() const { return 1.0; }
};

} // namespace sb::continuum
