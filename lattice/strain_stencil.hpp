// Setup of the least-squares local strain (see StrainStencil in lattice.hpp).
#pragma once

#include "lattice/lattice.hpp"

namespace sb::lattice {

/// g_pk = A_p^+ d_pk for every adjacency entry. Eigen directions of A_p with
/// lambda < rank_tolerance * lambda_max are dropped (pseudo-inverse); such particles are listed
/// in rank_deficient.
StrainStencil build_strain_stencil(const Particles& particles, const Adjacency& adjacency,
                                   double rank_tolerance = 1e-6);

} // namespace sb::lattice
