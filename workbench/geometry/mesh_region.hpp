// Part of a mesh: the cells a predicate keeps, with the nodes they use (renumbered), the bodies
// that keep a cell (renumbered; a body left without cells is dropped) and the boundary faces
// whose nodes all remain. Surfaces and gauge planes stay as the whole mesh has them, so a gauge
// plane keeps its centre and extent. The coupled run cuts each method's mesh to its region this
// way (coupling/coupled_model.hpp): a face on the cut becomes a boundary face of the part.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <cstddef>
#include <functional>

namespace sb {

Mesh keep_cells(const Mesh& mesh, const std::function<bool(std::size_t cell)>& keep);

/// The lattice's region of a coupled scene: the cells all of whose nodes lie at z <= z_max (so
/// that every particle left has a bond inside the overlap, where the lattice's weight is > 0).
Mesh cells_below(const Mesh& mesh, double z_max);
/// The continuum's region: the cells whose centroid lies at z >= z_min.
Mesh cells_above(const Mesh& mesh, double z_min);

} // namespace sb
