// Derived topology of a lattice: bond order and law groups, CSR adjacency, connected components,
// surface flags and strain stencils, all recomputed from particles + bonds + boundary faces.
// Called once after the lattice is built and again after particles are removed (porosity).
#pragma once

#include "lattice/lattice.hpp"

namespace sb::lattice {

/// Sorts the bonds by (body, i, j) (i < j enforced), forms the law groups, and rebuilds
/// adjacency, components, on_surface and the strain stencil (its particles on `threads`: the same
/// stencil for any count).
void finalize_topology(Lattice& lattice, int threads = 1);

/// Keeps the particles with keep[p] != 0 (in their order) and the bonds and boundary faces
/// between kept particles, then calls finalize_topology. Returns the number removed.
std::size_t keep_particles(Lattice& lattice, const std::vector<unsigned char>& keep,
                           int threads = 1);

/// Applies a permutation to every per-particle array (order[new] = old) and renumbers bonds and
/// boundary faces accordingly (does not re-finalize).
void permute_particles(Lattice& lattice, const std::vector<int>& order);

} // namespace sb::lattice
