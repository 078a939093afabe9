#include "continuum/mesh_import.hpp"

#include "continuum/cell_order_cache.hpp"
#include "workbench/base/error.hpp"

#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <unordered_map>

namespace sb::continuum {

namespace {

// gmsh numbers a hexahedron's bottom face counter-clockwise (0,1,2,3), then the top (4..7);
// deal.II numbers the vertices lexicographically (x fastest, then y, then z).
constexpr std::array<int, 8> gmsh_to_dealii{0, 1, 3, 2, 4, 5, 7, 6};

using FaceKey = std::array<unsigned int, 4>;

FaceKey sorted_key(std::array<unsigned int, 4> v) {
  std::sort(v.begin(), v.end());
  return v;
}

struct FaceKeyLess {
  bool operator()(const FaceKey& a, const FaceKey& b) const { return a < b; }
};

/// Coincident-but-distinct nodes used by two different bodies mean a non-conforming interface:
/// waves would not cross it. Nodes are bucketed on a grid much finer than any cell.
void check_conforming(const sb::Mesh& mesh, const std::set<std::string>& separate_bodies) {
  const int npc = mesh.nodes_per_cell();
  std::vector<int> node_body(mesh.nodes.size(), -1);
  double min_edge = std::numeric_limits<double>::max();
  for (size_t c = 0; c < mesh.n_cells(); ++c) {
    for (int k = 0; k < npc; ++k)
      node_body[mesh.cells[c * npc + k]] = mesh.cell_body[c];
    const auto& a = mesh.nodes[mesh.cells[c * npc]];
    const auto& b = mesh.nodes[mesh.cells[c * npc + 1]];
    min_edge = std::min(min_edge, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  const double tol = 1e-6 * min_edge;
  std::map<std::array<long long, 3>, size_t> seen;
  for (size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (node_body[n] < 0) continue;
    std::array<long long, 3> key;
    for (int d = 0; d < 3; ++d)
      key[d] = std::llround(mesh.nodes[n][d] / tol);
    auto [it, inserted] = seen.emplace(key, n);
    if (inserted) continue;
    const auto& a = mesh.bodies[node_body[n]].name;
    const auto& b = mesh.bodies[node_body[it->second]].name;
    if (a == b || separate_bodies.count(a) || separate_bodies.count(b)) continue;
    throw sb::InputError(fmt::format(
        "continuum mesh: bodies '{}' and '{}' touch at ({:.6g}, {:.6g}, {:.6g}) m without sharing "
        "nodes (non-conforming interface; mesh the bonded layers as one coherent geometry)",
        a, b, mesh.nodes[n][0], mesh.nodes[n][1], mesh.nodes[n][2]));
  }
}

/// gmsh's nodes carry round-off of ~1e-12 h (a transfinite square puts its "x = 0" nodes at
/// +-2.75e-15 m at h = 1 mm). MatrixFree stores the geometry of cells whose Jacobians agree to
/// ~2e-9 only once, so such near-translates would silently get a perturbed geometry (observed:
/// 3e-12 relative in the force against an FEValues loop). Snapping every coordinate to a
/// power-of-two grid of about 1e-6 h makes exact translates bit-identical and keeps distinct
/// cells 1e-6 apart, far above that tolerance; the geometry moves by < 1e-6 h.
double snapping_grid(const sb::Mesh& mesh) {
  double min_edge = std::numeric_limits<double>::max();
  for (size_t c = 0; c < mesh.n_cells(); ++c) {
    const auto& a = mesh.nodes[mesh.cells[8 * c]];
    const auto& b = mesh.nodes[mesh.cells[8 * c + 1]];
    min_edge = std::min(min_edge, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  return std::exp2(std::floor(std::log2(min_edge * 1e-6)));
}

} // namespace

void make_triangulation(const sb::Mesh& mesh, const std::set<std::string>& separate_bodies,
                        dealii::Triangulation<3>& tria, const std::filesystem::path& cache_dir,
                        bool* order_from_cache) {
  if (mesh.kind != sb::MeshKind::hexahedral)
    throw sb::InputError("continuum mesh: needs a hexahedral mesh (got tetrahedra)");
  if (mesh.n_cells() == 0) throw sb::InputError("continuum mesh: the mesh has no cells");
  if (mesh.cells.size() != 8 * mesh.n_cells())
    throw sb::InputError("continuum mesh: cells array does not hold 8 nodes per hexahedron");
  check_conforming(mesh, separate_bodies);

  // Compact numbering of the nodes the cells use, coordinates snapped to a binary grid.
  const double grid = snapping_grid(mesh);
  std::vector<int> compact(mesh.nodes.size(), -1);
  std::vector<dealii::Point<3>> vertices;
  for (int n : mesh.cells)
    if (compact.at(n) < 0) {
      compact[n] = static_cast<int>(vertices.size());
      dealii::Point<3> p;
      for (int d = 0; d < 3; ++d)
        p[d] = std::round(mesh.nodes[n][d] / grid) * grid;
      vertices.push_back(p);
    }

  std::vector<dealii::CellData<3>> cells(mesh.n_cells());
  for (size_t c = 0; c < mesh.n_cells(); ++c) {
    for (int k = 0; k < 8; ++k)
      cells[c].vertices[gmsh_to_dealii[k]] = compact[mesh.cells[8 * c + k]];
    const int body = mesh.cell_body[c];
    if (body < 0 || body >= static_cast<int>(mesh.bodies.size()))
      throw sb::InputError(fmt::format("continuum mesh: cell {} has body index {} (of {})", c, body,
                                       mesh.bodies.size()));
    cells[c].material_id = static_cast<dealii::types::material_id>(body);
  }
  dealii::GridTools::invert_all_negative_measure_cells(vertices, cells);
  const bool cached = consistently_order_cells_cached(cells, cache_dir);
  if (order_from_cache) *order_from_cache = cached;
  tria.create_triangulation(vertices, cells, dealii::SubCellData());

  // Boundary ids from the physical surfaces (interior gauge faces never match a boundary face).
  std::map<FaceKey, int, FaceKeyLess> face_surface;
  const int npf = mesh.nodes_per_face();
  for (size_t f = 0; f < mesh.face_surface.size(); ++f) {
    std::array<unsigned int, 4> v{};
    bool used = true;
    for (int k = 0; k < npf; ++k) {
      const int c = compact.at(mesh.faces[npf * f + k]);
      if (c < 0) used = false;
      v[k] = static_cast<unsigned int>(c);
    }
    if (used) face_surface.emplace(sorted_key(v), mesh.face_surface[f]);
  }
  for (const auto& cell : tria.active_cell_iterators())
    for (const unsigned int f : cell->face_indices()) {
      if (!cell->at_boundary(f)) continue;
      std::array<unsigned int, 4> v{};
      for (unsigned int k = 0; k < 4; ++k)
        v[k] = cell->face(f)->vertex_index(k);
      const auto it = face_surface.find(sorted_key(v));
      cell->face(f)->set_boundary_id(it == face_surface.end() ? 0
                                                              : boundary_id_of_surface(it->second));
    }
}

} // namespace sb::continuum
