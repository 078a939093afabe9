// Kernel: local strain of every particle from the displacements (least squares, Eq. 3).
#pragma once

#include "lattice/lattice.hpp"

namespace sb::lattice {

/// strain[6p..6p+5] = sym sum_k (u_k - u_p) (x) g_pk, as xx yy zz yz xz xy.
void compute_local_strains(const Adjacency& adjacency, const StrainStencil& stencil,
                           const double* u, double* strain, std::size_t particle_count,
                           int threads);

} // namespace sb::lattice
