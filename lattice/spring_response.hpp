// What a bond law gets (the bond's deformations) and gives back (its forces), shared by every
// law in law_*.hpp. Each law is a struct with
//   static constexpr bool stateful;   struct State;
//   static SpringResponse respond(const LawParameters&, State&, const BondDeformation&);
//   static double stored_energy(const LawParameters&, const State&, const BondDeformation&);
//   static double damage(const State&);   // 0 intact .. 1 broken, for output
// and is registered by name in law_registry.cpp. The shear spring force is
// shear_factor * k_s * s, so a law only decides whether (and how much of) it acts.
#pragma once

namespace sb::lattice {

struct BondDeformation {
  double delta = 0;         // normal deformation (u_j - u_i).n, m; > 0 in tension
  double shear2 = 0;        // |s|^2, m^2 (the breaks compare it with u_s*^2: no sqrt)
  double kn = 0, ks = 0;    // spring stiffness, N/m
  double length = 0;        // reference length, m
  double normal_factor = 1; // on the normal thresholds (lattice.thresholds = "equalized"), else 1
  double time = 0;          // s (rate laws)
  double dt = 0;            // s since the previous update of this bond (rate laws)
  bool near_yield = false;  // an end particle has a yielded bond of this law (previous update)
};

struct SpringResponse {
  double fn = 0;           // normal spring force, N, tension > 0
  double shear_factor = 1; // the shear spring acts with shear_factor * k_s
  double dissipated = 0;   // energy dissipated in this update, J
};

/// A broken bond is a zero-strength contact between its two particles: it pushes back when
/// compressed (the springs' reference length) and carries no tension and no shear.
inline double broken_bond_force(double delta, double kn) {
  return delta < 0 ? kn * delta : 0.0;
}

inline double broken_bond_energy(double delta, double kn) {
  return delta < 0 ? 0.5 * kn * delta * delta : 0.0;
}

} // namespace sb::lattice
