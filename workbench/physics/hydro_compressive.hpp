// The formulas of the seed's hydro-compressive spring that both methods' laws evaluate (the
// lattice's hydro / hydro_rate springs, lattice/law_hydro*.hpp; the continuum's rock bundle,
// continuum/law_rock.hpp), in one place so the two cannot drift apart. Units are the caller's:
// deformations (m) in the lattice, strains in the continuum.
#pragma once

#include <algorithm>

namespace sb {

/// Eq. 10 over the spring stiffness: F(c) / k on the loading envelope at compression c >= 0,
/// with yield compressions c1 < c2 and stiffness factors b1, b2 after them (clamped at 0).
inline double tri_linear_envelope(double c, double c1, double c2, double b1, double b2) {
  double F;
  if (c <= c1)
    F = c;
  else if (c <= c2)
    F = c1 + b1 * (c - c1);
  else
    F = c1 + b1 * (c2 - c1) + b2 * (c - c2);
  return std::max(F, 0.0);
}

/// Eq. 21-22: the factor on the yield compressions for the average loading rate v (same unit as
/// v_ref).
inline double rate_factor(double v, double v_ref, double alpha) {
  return alpha * v > v_ref ? alpha * v / v_ref : 1.0;
}

} // namespace sb
