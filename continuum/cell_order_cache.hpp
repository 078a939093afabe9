// deal.II needs the lines of a hexahedral mesh consistently oriented (GridTools::
// consistently_order_cells). For the headline plate (131 275 hexes, an O-grid gmsh does not
// orient consistently) that is 1.1 s of a ~3 s setup, and it is the same every run of the same
// mesh: like the meshes themselves, the ordered cells are kept in the mesh cache, keyed by a hash
// of the cells, and checked on reading (each cell must hold the same vertices).
#pragma once

#include <deal.II/grid/tria_description.h>

#include <filesystem>
#include <vector>

namespace sb::continuum {

/// consistently_order_cells(cells), read from / written to `cache_dir` (empty: not cached). A
/// cache that cannot be read or written is recomputed / skipped, never an error. True when the
/// order came from the cache.
bool consistently_order_cells_cached(std::vector<dealii::CellData<3>>& cells,
                                     const std::filesystem::path& cache_dir);

} // namespace sb::continuum
