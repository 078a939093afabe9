// Lattice realizations: one tetrahedral mesh is one sample of a random lattice. Realization r >= 1
// is a seeded, statistically equivalent variant of gmsh's mesh of the same size, made where gmsh
// makes its mesh: between the surface mesh and the volume mesh, every surface node is moved
// within its surface by a random step of at most `kRealizationAmplitude` x its shortest surface
// edge (nodes on the geometry's curves and points stay, so every surface and physical group keeps
// its exact outline); gmsh then builds the tetrahedra and places the interior nodes itself. A
// change of the surface nodes changes every interior node gmsh inserts, so each realization has
// its own interior point set and topology, with gmsh's own size and quality. A move is accepted
// only when every surface triangle around the node keeps its orientation and at least a quarter
// of its area; otherwise half the step is tried, then none.
// Realization 0 is gmsh's mesh as it comes (the lattice of earlier versions).
//
// Internal to geometry.cpp (it works on the gmsh model of a GmshSession).
#pragma once

namespace sb {

/// Bump when the perturbation changes: cached realizations are then meshed again.
constexpr const char* kRealizationVersion = "surface-perturb-1";
/// Largest step, in units of a node's shortest surface edge.
constexpr double kRealizationAmplitude = 0.1;

/// Moves the surface nodes of the current gmsh model's 2D mesh for realization r (r = 0:
/// nothing). The draws come from a generator seeded with r, taken surface by surface and node by
/// node in tag order, so a realization is reproduced bit for bit. Throws std::string (gmsh's way)
/// or InputError for r < 0.
void perturb_surface_mesh(long r);

} // namespace sb
