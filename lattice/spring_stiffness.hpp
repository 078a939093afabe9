// Spring stiffness of the DLSM from the macroscopic elastic constants (seed Eq. 5-7).
//
// For an isotropic distribution of bonds the affine (bond-virial) stress of normal springs k_n
// and multi-body shear springs k_s is sigma = lambda tr(eps) I + 2 mu eps with
//   lambda = alpha (k_n - k_s) / 15,  2 mu = alpha (2 k_n + 3 k_s) / 15,
// and inverting gives Eq. 5-6. alpha^3D = sum l^2 / V is the lattice coefficient (Eq. 7).
#pragma once

namespace sb::lattice {

struct SpringStiffness {
  double kn = 0; // N/m
  double ks = 0; // N/m (negative for nu > 0.25)
};

/// Eq. 5-6: k_n = 3E / (alpha (1 - 2 nu)), k_s = 3 (1 - 4 nu) E / (alpha (1 + nu)(1 - 2 nu)).
/// Throws InputError unless E > 0, -1 < nu < 0.5 and alpha > 0.
SpringStiffness spring_stiffness(double E, double nu, double alpha);

/// Eq. 7: alpha^3D = sum_i l_i^2 / V (1/m). Throws InputError unless volume > 0.
double lattice_coefficient(double sum_length_squared, double volume);

/// The isotropic constants a lattice of coefficient alpha and springs (kn, ks) has: the inverse
/// of spring_stiffness (used to state what a lattice measures back).
struct IsotropicConstants {
  double lambda = 0, mu = 0, E = 0, nu = 0;
};
IsotropicConstants isotropic_constants(double kn, double ks, double alpha);

} // namespace sb::lattice
