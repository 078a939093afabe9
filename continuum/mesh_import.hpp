// sb::Mesh (gmsh hexahedra, shared with the lattice) -> deal.II Triangulation<3>.
//
// Built directly with create_triangulation from CellData (GridIn::read_msh throws on the interior
// gauge surfaces, ../shared/DESIGN.md). Cells get material_id = body index; every true boundary
// face that belongs to a physical surface gets boundary_id = surface index + 1 (0: none), so the
// rollers and the impact faces are found by name. Interior gauge planes are left to the gauges
// (continuum/gauges.hpp), which find the cell faces that lie on each plane.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <deal.II/grid/tria.h>

#include <filesystem>
#include <set>
#include <string>

namespace sb::continuum {

inline dealii::types::boundary_id boundary_id_of_surface(int surface_index) {
  return static_cast<dealii::types::boundary_id>(surface_index + 1);
}

/// Fills `tria` (which must be empty) from a hexahedral mesh. Throws sb::InputError for a mesh
/// that is not hexahedral, has no cells, a body index out of range, or bodies that touch without
/// sharing nodes (coincident but distinct nodes between two bodies, a non-conforming interface);
/// bodies named in `separate_bodies` (the flyer) may touch others that way, since they meet
/// through contact, not through shared nodes. `cache_dir` keeps the consistently ordered cells
/// (cell_order_cache.hpp; empty: computed every time); `order_from_cache` tells which it was.
void make_triangulation(const sb::Mesh& mesh, const std::set<std::string>& separate_bodies,
                        dealii::Triangulation<3>& tria, const std::filesystem::path& cache_dir = {},
                        bool* order_from_cache = nullptr);

} // namespace sb::continuum
