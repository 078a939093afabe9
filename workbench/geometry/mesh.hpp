// The mesh both methods are built from: one gmsh .geo file, meshed as tetrahedra (lattice) or
// hexahedra (continuum), with the same physical groups. Plain arrays, SI units (metres).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sb {

using Vec3 = std::array<double, 3>;

enum class MeshKind { tetrahedral, hexahedral };

/// A named physical group of the .geo file (a body volume or a surface such as a gauge plane).
struct PhysicalGroup {
  int dim = 3; // 3: volume (body), 2: surface
  int tag = 0; // gmsh physical tag
  std::string name;
};

/// A gauge plane as the geometry gives it: a point on it, its unit normal, and the radius of the
/// largest disk around `center` that lies on the surface (both methods find what the plane cuts).
struct GaugePlane {
  std::string surface;      // physical surface name
  Vec3 center{0, 0, 0};     // centroid of the surface
  Vec3 normal{0, 0, 1};     // unit normal, oriented along +z (the impact direction) when possible
  double extent_radius = 0; // radius of the largest disk around center on the surface
};

struct Mesh {
  MeshKind kind = MeshKind::tetrahedral;
  std::vector<Vec3> nodes; // metres
  // Cells: 4 node indices (tet) or 8 (hex, gmsh/VTK ordering), flattened.
  std::vector<int> cells;
  std::vector<int> cell_body;        // index into `bodies` for each cell
  std::vector<PhysicalGroup> bodies; // 3D physical groups, in the order cell_body uses
  // Boundary faces: 3 (tri) or 4 (quad) node indices, flattened, with the 2D physical group each
  // belongs to (index into `surfaces`). Interior surfaces (gauge planes) are listed too; the
  // continuum must hand deal.II only true boundary faces.
  std::vector<int> faces;
  std::vector<int> face_surface;
  std::vector<PhysicalGroup> surfaces; // 2D physical groups
  std::vector<GaugePlane> planes;      // one per 2D physical group, same order as `surfaces`

  int nodes_per_cell() const { return kind == MeshKind::tetrahedral ? 4 : 8; }
  int nodes_per_face() const { return kind == MeshKind::tetrahedral ? 3 : 4; }
  size_t n_cells() const { return cell_body.size(); }
  int body_index(const std::string& name) const {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int surface_index(const std::string& name) const {
    for (size_t i = 0; i < surfaces.size(); ++i)
      if (surfaces[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

} // namespace sb
