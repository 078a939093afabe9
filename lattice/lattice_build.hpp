// Lattice from the shared tetrahedral mesh: nodes -> particles, edges -> bonds (DESIGN.md,
// "Lattice (DLSM) essentials").
//
// - mass: each tet gives rho_body x V_tet / 4 to each of its nodes (so interface nodes of the
//   conforming specimen stack carry mass from both sides);
// - bond stiffness: Eq. 5-6 with alpha^3D either `local` (per particle alpha_p = 1/2 sum_{bonds
//   of p} l^2 / V_p, a bond taking the mean of its two ends) or `global` (Eq. 7 over each body);
// - bonds between bodies: an edge of the conforming stack that lies in an interface belongs to
//   tets of both bodies. Its k_n and k_s are the volume-weighted mean over the tets that hold
//   it of each tet's body stiffness (what a finite-element assembly does with an edge shared by
//   two materials: a parallel, Voigt mix). Its law is that of the body with the larger share.
//   The specimen layers (marble1 / marble2 / pmma) share nodes, so they are bonded: the
//   specimen-backing interface is glued, it carries tension. The flyer shares no nodes with the
//   specimen and meets it only through contact.
#pragma once

#include "lattice/lattice.hpp"
#include "workbench/geometry/mesh.hpp"
#include "workbench/input/lattice_settings.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

// AlphaMode (lattice_settings.hpp): `relaxed` and `matched` build like `local`; the caller
// stiffens the materials (relaxed_calibration.hpp): `relaxed` through E, `matched` through the
// two spring factors.

struct BodyElastic {
  std::string name;
  double density = 0; // kg/m^3
  double E = 0;       // Pa
  double nu = 0;
  double kn_factor = 1.0; // the body's normal springs k_n (Eq. 5) times this
  double ks_factor = 1.0; // and its shear springs k_s (Eq. 6) times this
};

struct BuildReport {
  std::size_t mesh_nodes = 0;
  std::size_t tets = 0;
  std::size_t inverted_tets = 0;   // negative orientation in the mesh (volume taken as |V|)
  std::vector<double> body_alpha;  // Eq. 7 per body (always reported), 1/m
  std::vector<double> body_volume; // m^3
};

/// `bodies` is indexed like mesh.bodies. Throws InputError for a mesh that is not tetrahedral,
/// a body without material, or a degenerate (zero-volume) tet. The walk over the boundary faces
/// and the strain stencils run on `threads` (the same lattice for any count).
Lattice build_lattice(const Mesh& mesh, const std::vector<BodyElastic>& bodies, AlphaMode alpha,
                      BuildReport* report = nullptr, int threads = 1);

} // namespace sb::lattice
