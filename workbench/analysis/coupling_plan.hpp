// What a scene's [coupling] asks of each method, counted on its meshes before anything runs (for
// `check`): the lattice's particles (the tet mesh's nodes at the particle size) below the
// overlap's far end, the continuum's cells above the interface plane, both shares of the whole
// scene, and the overlap's part of each. A coupled run costs about the lattice's share of a
// lattice run plus the continuum's share of a continuum run.
#pragma once

#include "workbench/geometry/mesh.hpp"
#include "workbench/input/scene.hpp"

#include <cstddef>
#include <string>

namespace sb {

struct CouplingPlan {
  double interface_z = 0, overlap_end_z = 0; // m
  std::size_t lattice_particles = 0, all_particles = 0, overlap_particles = 0;
  std::size_t continuum_cells = 0, all_cells = 0, overlap_cells = 0;
  double continuum_cell_step = 0; // s: min over the continuum region's cells of h / c_L
};

/// `lattice_mesh`: the tet mesh at lattice.particle_size; `continuum_mesh`: the hex mesh at
/// continuum.mesh_size. Requires scene.coupling.
CouplingPlan plan_coupling(const Scene& scene, const Mesh& lattice_mesh,
                           const Mesh& continuum_mesh);

/// The lines `check` prints.
std::string describe_coupling_plan(const Scene& scene, const CouplingPlan& plan);

} // namespace sb
