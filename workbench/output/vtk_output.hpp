// Field output for ParaView: VTK XML unstructured grids (.vtu) of a mesh or of lattice
// particles, and .pvd collections that put a series of snapshots on a time axis.
// Every file is written atomically (a temporary file in the same folder, then rename), so a
// viewer that polls the folder never reads half a file.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sb {

/// A named field with `components` values per point (or per cell): 1 = scalar, 3 = vector,
/// stored point after point (`values.size() == count * components`).
struct VtkField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// Writes the mesh's cells (tetrahedra or hexahedra, coordinates in metres) with the cell data
/// "body" (index into mesh.bodies), plus optional point fields (one tuple per mesh node) and cell
/// fields (one tuple per cell). Throws sb::InputError if a field has the wrong size or the file
/// cannot be written.
void write_mesh_vtu(const Mesh& mesh, const std::filesystem::path& file,
                    const std::vector<VtkField>& point_fields = {},
                    const std::vector<VtkField>& cell_fields = {});

/// Writes points (lattice particles; one VTK vertex cell each) with named point fields.
void write_points_vtu(const std::filesystem::path& file, const std::vector<Vec3>& points,
                      const std::vector<VtkField>& point_fields);

/// Writes a ParaView collection: one <DataSet timestep=... file=...> per (time in s, file name),
/// file names relative to the .pvd's folder.
void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& snapshots);
/// The same with several files per time, as parts 0, 1, ... of one dataset (a coupled run's
/// lattice and continuum, shown together).
void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::vector<std::string>>>& snapshots);

} // namespace sb
