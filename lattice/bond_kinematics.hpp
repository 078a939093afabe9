// Deformations of one bond (small-displacement kinematics, reference normal n from i to j):
//   normal deformation (Eq. 1):  delta = (u_j - u_i) . n            (> 0 stretches the spring)
//   shear deformation  (Eq. 3):  s = l (eps_b n - (n . eps_b n) n),  eps_b = (eps_i + eps_j)/2
// The bond force on particle i is F_b = f_n n + f_s (and -F_b on j in the pairwise picture);
// this F_b is what the stress gauge (Eq. 8) and the bond-virial stress sum.
#pragma once

namespace sb::lattice {

[[gnu::always_inline]] inline double normal_deformation(const double* u, int i, int j,
                                                        const double* n) {
  return (u[3 * j] - u[3 * i]) * n[0] + (u[3 * j + 1] - u[3 * i + 1]) * n[1] +
         (u[3 * j + 2] - u[3 * i + 2]) * n[2];
}

/// s = l (eps n - (n . eps n) n) for eps the mean of the two strains (6 values xx yy zz yz xz xy).
[[gnu::always_inline]] inline void shear_deformation(const double* ei, const double* ej,
                                                     const double* n, double l, double* s) {
  const double xx = 0.5 * (ei[0] + ej[0]), yy = 0.5 * (ei[1] + ej[1]), zz = 0.5 * (ei[2] + ej[2]);
  const double yz = 0.5 * (ei[3] + ej[3]), xz = 0.5 * (ei[4] + ej[4]), xy = 0.5 * (ei[5] + ej[5]);
  const double t0 = xx * n[0] + xy * n[1] + xz * n[2];
  const double t1 = xy * n[0] + yy * n[1] + yz * n[2];
  const double t2 = xz * n[0] + yz * n[1] + zz * n[2];
  const double tn = t0 * n[0] + t1 * n[1] + t2 * n[2];
  s[0] = l * (t0 - tn * n[0]);
  s[1] = l * (t1 - tn * n[1]);
  s[2] = l * (t2 - tn * n[2]);
}

} // namespace sb::lattice
