// The stiffness of a small patch of the lattice with everything around it held fixed: the
// principal block K_PP of the elastic stiffness (normal springs and the conservative multi-body
// shear of bond_kinematics.hpp, with the strain stencils the kept particles would have) over
// P = a particle and its kept bonded neighbours. A body with nu > 0.25 has negative shear springs
// (k_s / k_n = (1 - 4 nu) / (1 + nu)); a full lattice holds them, but a particle whose bonds the
// pores have thinned can be left with a patch whose K_PP has a negative eigenvalue: a mode that
// grows like exp(sqrt(-lambda / m) t) whatever the time step (measured on the 74 mm plate at
// porosity 0.2: a PMMA rim particle with 6 bonds, -9e5 N/m, its speed growing by 1.55 /us).
#pragma once

#include "lattice/lattice.hpp"

#include <limits>
#include <vector>

namespace sb::lattice {

struct PatchStiffness {
  double lambda_min = 0; // smallest eigenvalue of K_PP, N/m
  double lambda_max = 0; // largest, N/m
  int dominant = -1;     // the particle of P with the largest share of that eigenvalue's mode
  bool definite = false; // every eigenvalue above margin x the largest diagonal entry
};

/// K_PP of particle p's patch over the particles with keep[] != 0 (bonds to removed particles
/// gone, stencils rebuilt from the kept neighbours). With a finite `margin`, a patch whose every
/// eigenvalue is above margin x its largest diagonal entry returns at once (definite, found by a
/// Cholesky factorisation, no eigenvalues); otherwise the eigenvalues and the dominant particle
/// are computed, and `definite` says whether lambda_min is above that limit.
PatchStiffness patch_stiffness(const Lattice& lattice, const std::vector<unsigned char>& keep,
                               int p, double margin = std::numeric_limits<double>::quiet_NaN());

} // namespace sb::lattice
