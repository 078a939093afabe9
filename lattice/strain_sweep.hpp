// Kernel: local strain of every particle from the displacements (least squares, Eq. 3).
#pragma once

#include "lattice/lattice.hpp"

namespace sb::lattice {

/// strain[6p..6p+5] = sym sum_k (u_k - u_p) (x) g_pk, as xx yy zz yz xz xy. In the same pass
/// force_to_clear[3p..] and hstress_to_clear[6p..] are set to 0 where given (the sums the bond
/// sweep adds to next: no pass of their own).
void compute_local_strains(const Adjacency& adjacency, const StrainStencil& stencil,
                           const double* u, double* strain, double* force_to_clear,
                           double* hstress_to_clear, std::size_t particle_count, int threads);

} // namespace sb::lattice
