#include "workbench/geometry/mesh_region.hpp"

#include <algorithm>

namespace sb {

Mesh keep_cells(const Mesh& mesh, const std::function<bool(std::size_t)>& keep) {
  Mesh part;
  part.kind = mesh.kind;
  part.surfaces = mesh.surfaces;
  part.planes = mesh.planes;
  const std::size_t npc = static_cast<std::size_t>(mesh.nodes_per_cell());
  std::vector<int> node_map(mesh.nodes.size(), -1), body_map(mesh.bodies.size(), -1);
  for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
    if (!keep(c)) continue;
    const int b = mesh.cell_body[c];
    if (body_map[static_cast<std::size_t>(b)] < 0) {
      body_map[static_cast<std::size_t>(b)] = static_cast<int>(part.bodies.size());
      part.bodies.push_back(mesh.bodies[static_cast<std::size_t>(b)]);
    }
    part.cell_body.push_back(body_map[static_cast<std::size_t>(b)]);
    for (std::size_t k = 0; k < npc; ++k) {
      int& n = node_map[static_cast<std::size_t>(mesh.cells[c * npc + k])];
      if (n < 0) {
        n = static_cast<int>(part.nodes.size());
        part.nodes.push_back(mesh.nodes[static_cast<std::size_t>(mesh.cells[c * npc + k])]);
      }
      part.cells.push_back(n);
    }
  }
  const std::size_t npf = static_cast<std::size_t>(mesh.nodes_per_face());
  for (std::size_t f = 0; f < mesh.face_surface.size(); ++f) {
    const auto first = mesh.faces.begin() + static_cast<long>(f * npf);
    if (std::any_of(first, first + static_cast<long>(npf),
                    [&](int n) { return node_map[static_cast<std::size_t>(n)] < 0; }))
      continue;
    for (std::size_t k = 0; k < npf; ++k)
      part.faces.push_back(node_map[static_cast<std::size_t>(mesh.faces[f * npf + k])]);
    part.face_surface.push_back(mesh.face_surface[f]);
  }
  return part;
}

Mesh cells_below(const Mesh& mesh, double z_max) {
  const std::size_t npc = static_cast<std::size_t>(mesh.nodes_per_cell());
  return keep_cells(mesh, [&](std::size_t c) {
    for (std::size_t k = 0; k < npc; ++k)
      if (mesh.nodes[static_cast<std::size_t>(mesh.cells[c * npc + k])][2] > z_max) return false;
    return true;
  });
}

Mesh cells_above(const Mesh& mesh, double z_min) {
  const std::size_t npc = static_cast<std::size_t>(mesh.nodes_per_cell());
  return keep_cells(mesh, [&](std::size_t c) {
    double z = 0;
    for (std::size_t k = 0; k < npc; ++k)
      z += mesh.nodes[static_cast<std::size_t>(mesh.cells[c * npc + k])][2];
    return z / static_cast<double>(npc) >= z_min;
  });
}

} // namespace sb
