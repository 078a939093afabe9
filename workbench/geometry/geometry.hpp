// Shared geometry: one parameterised gmsh .geo file, meshed through the gmsh C++ API as
// tetrahedra (the lattice: nodes -> particles, edges -> bonds) or hexahedra (the continuum), with
// the same physical groups. Meshes are cached on disk by a hash of everything that determines
// them, so a scene that is run twice meshes once.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sb {

/// Meshes `geo` at mesh size `size_m` (metres) as `kind`, with the .geo's DefineConstant values
/// overridden by `parameters` (in the .geo's own units, millimetres for the files in meshes/).
/// The constants `h` (mesh size, mm) and `kind` (0 tet, 1 hex) are set from size_m and kind, so
/// `parameters` may not name them. Every field of the Mesh is filled: nodes in metres (only those
/// used by 3D cells, numbered compactly), cells with their body, every element of every 2D
/// physical group as a face (interior gauge planes included), and one GaugePlane per surface.
/// With a non-empty cache_dir the mesh is read from / written to a binary file there, keyed by a
/// hash of (file content, parameters, size, kind); a hit does not run gmsh.
/// `realization` r >= 1 (tetrahedra only) moves the nodes to the r-th seeded lattice of this size
/// (mesh_realization.hpp) before caching; 0 is gmsh's mesh as meshed.
/// Throws sb::InputError (one line) for a missing file, an unknown parameter, a meshing failure,
/// a volume in no physical group or a mesh that is not all tetrahedra / all hexahedra.
Mesh generate_mesh(const std::filesystem::path& geo,
                   const std::map<std::string, double>& parameters, double size_m, MeshKind kind,
                   const std::filesystem::path& cache_dir, long realization = 0);

/// The names of the constants the .geo file declares with DefineConstant (file order), i.e. the
/// keys a case may override. Throws sb::InputError if the file cannot be read.
std::vector<std::string> geometry_parameter_names(const std::filesystem::path& geo);

/// Volume (m^3) of the cells of body index `body` (index into mesh.bodies). Signed volumes are
/// summed, so an inverted cell would show up as a deficit. Hexahedra are integrated exactly
/// (trilinear map, 2x2x2 Gauss points).
double body_volume(const Mesh& mesh, int body);

/// The size h = V / A_max of hexahedron `cell` (its volume over its largest face's area, faces by
/// the cross product of their diagonals): the length the continuum's h / c step estimate uses.
double hex_cell_size(const Mesh& mesh, size_t cell);

/// Signed volume of the tetrahedron (a, b, c, d): positive when (b-a, c-a, d-a) is right-handed.
double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Area (m^2) of the faces of surface index `surface` (index into mesh.surfaces). Quadrilaterals
/// use half the cross product of the diagonals (exact for planar quads).
double surface_area(const Mesh& mesh, int surface);

/// The plane of the faces of one surface: area-weighted centroid, unit normal of the
/// least-squares plane through the surface's nodes (oriented +z when it has a z component), and
/// the radius of the largest disk around the centroid inside the surface (the distance from the
/// centroid to the nearest boundary edge of the face set).
GaugePlane fit_gauge_plane(const Mesh& mesh, int surface);

} // namespace sb
