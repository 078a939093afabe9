// Deformations of one bond (small-displacement kinematics, reference normal n from i to j):
//   normal deformation (Eq. 1):  delta = (u_j - u_i) . n            (> 0 stretches the spring)
//   shear deformation  (Eq. 3):  s = l (eps_b n - (n . eps_b n) n),  eps_b = (eps_i + eps_j)/2
// The bond force on particle i is F_b = f_n n + f_s (and -F_b on j in the pairwise picture);
// this F_b is what the stress gauge (Eq. 8) and the bond-virial stress sum.
#pragma once

#include <array>

#include "lattice/vec4.hpp"

namespace sb::lattice {

// Lanes x, y, z of 4-wide vectors (lattice/vec4.hpp; lane 3 is never stored): the bond sweep keeps
// them in registers, and every lane computes what the scalar expression would, in its order.

/// delta = (u_j - u_i) . n.
SB_INLINE double normal_deformation(v4d ui, v4d uj, v4d n) {
  return dot3(uj - ui, n);
}
[[gnu::always_inline]] inline double normal_deformation(const double* u, int i, int j,
                                                        const std::array<double, 3>& n) {
  return normal_deformation(load3(u + 3 * i), load3(u + 3 * j), load3(n.data()));
}

/// s = l (eps n - (n . eps n) n) for eps the mean of the two strains (6 values xx yy zz yz xz xy).
SB_INLINE v4d shear_deformation(const double* ei, const double* ej, v4d n, double l) {
  // The mean strain as (xx yy zz yz) and (zz yz xz xy), then its three columns.
  const v4d lo = 0.5 * (load4(ei) + load4(ej));
  const v4d hi = 0.5 * (load4(ei + 2) + load4(ej + 2));
  const v4d c0 = __builtin_shuffle(lo, hi, v4l{0, 7, 6, 3}); // xx xy xz
  const v4d c1 = __builtin_shuffle(lo, hi, v4l{7, 1, 3, 3}); // xy yy yz
  const v4d c2 = __builtin_shuffle(lo, hi, v4l{6, 5, 2, 3}); // xz yz zz
  const v4d t = (c0 * splat(n[0]) + c1 * splat(n[1])) + c2 * splat(n[2]);
  const double tn = dot3(t, n);
  return splat(l) * (t - splat(tn) * n);
}
inline void shear_deformation(const double* ei, const double* ej, const double* n, double l,
                              double* s) {
  const v4d v = shear_deformation(ei, ej, load3(n), l);
  for (int a = 0; a < 3; ++a)
    s[a] = v[a];
}

} // namespace sb::lattice
