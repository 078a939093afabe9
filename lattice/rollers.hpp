// Roller boundaries: particles on the scene's roller surfaces (e.g. "lateral" of the confined
// bar) keep zero velocity (hence zero displacement) along the surface normal and slide freely
// in the surface. A particle on an edge where two roller faces meet (normals x and y of a
// square prism) is constrained along both.
#pragma once

#include "lattice/lattice.hpp"
#include "workbench/geometry/mesh.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

struct RollerConstraints {
  std::vector<int> particle; // constrained particles
  std::vector<int> count;    // number of constrained directions (1..3)
  std::vector<double>
      direction; // 3 orthonormal unit vectors per particle (9 values), first count used

  std::size_t size() const { return particle.size(); }
  /// Removes the constrained components of a per-particle 3-vector field (velocity, force).
  void project(double* field) const;
  /// After a drift u += dt v with unconstrained v: removes the constrained components c of v and
  /// the dt c they added to u.
  void project_drift(double* v, double* u, double dt) const;
};

/// Constraints of the particles on the faces of `surfaces` (physical surface names of the mesh).
/// Face normals at a node are grouped when within 10 degrees of each other (a faceted cylinder
/// gives one radial direction); each group gives one direction. Throws InputError for a surface
/// the mesh does not have.
RollerConstraints build_rollers(const Mesh& mesh, const Lattice& lattice,
                                const std::vector<std::string>& surfaces);

} // namespace sb::lattice
