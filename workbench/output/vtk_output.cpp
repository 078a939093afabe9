// VTU / PVD writing with VTK 9 (vtkXMLUnstructuredGridWriter, binary appended, zlib).
#include "workbench/output/vtk_output.hpp"

#include "workbench/base/error.hpp"
#include "workbench/output/atomic_file.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <fstream>
#include <system_error>

namespace sb {
namespace {

vtkNew<vtkPoints> make_points(const std::vector<Vec3>& xs) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(xs.size()));
  for (size_t i = 0; i < xs.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), xs[i][0], xs[i][1], xs[i][2]);
  return points;
}

void add_fields(vtkDataSetAttributes* data, const std::vector<VtkField>& fields, size_t count,
                const std::filesystem::path& file, const char* where) {
  for (const auto& f : fields) {
    if (f.components < 1 || f.values.size() != count * size_t(f.components))
      throw InputError(file.string() + ": " + where + " field '" + f.name + "' has " +
                       std::to_string(f.values.size()) + " values, expected " +
                       std::to_string(count) + " x " + std::to_string(f.components));
    vtkNew<vtkDoubleArray> array;
    array->SetName(f.name.c_str());
    array->SetNumberOfComponents(f.components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(count));
    std::copy(f.values.begin(), f.values.end(), array->GetPointer(0));
    data->AddArray(array);
  }
}

void write_grid(vtkUnstructuredGrid* grid, const std::filesystem::path& file) {
  const auto tmp = temporary_next_to(file);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(tmp.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write the VTU file");
  }
  commit_temporary(tmp, file);
}

} // namespace

void write_mesh_vtu(const Mesh& mesh, const std::filesystem::path& file,
                    const std::vector<VtkField>& point_fields,
                    const std::vector<VtkField>& cell_fields) {
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(mesh.nodes));
  // gmsh and VTK order the corners of linear tetrahedra and hexahedra the same way.
  const int n = mesh.nodes_per_cell();
  const int type = mesh.kind == MeshKind::tetrahedral ? VTK_TETRA : VTK_HEXAHEDRON;
  grid->Allocate(static_cast<vtkIdType>(mesh.n_cells()));
  vtkIdType ids[8];
  for (size_t c = 0; c < mesh.n_cells(); ++c) {
    for (int k = 0; k < n; ++k)
      ids[k] = mesh.cells[c * n + k];
    grid->InsertNextCell(type, n, ids);
  }
  vtkNew<vtkIntArray> body;
  body->SetName("body");
  body->SetNumberOfTuples(static_cast<vtkIdType>(mesh.n_cells()));
  for (size_t c = 0; c < mesh.n_cells(); ++c)
    body->SetValue(static_cast<vtkIdType>(c), mesh.cell_body[c]);
  grid->GetCellData()->AddArray(body);
  add_fields(grid->GetPointData(), point_fields, mesh.nodes.size(), file, "point");
  add_fields(grid->GetCellData(), cell_fields, mesh.n_cells(), file, "cell");
  write_grid(grid, file);
}

void write_points_vtu(const std::filesystem::path& file, const std::vector<Vec3>& points,
                      const std::vector<VtkField>& point_fields) {
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(make_points(points));
  grid->Allocate(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) {
    vtkIdType id = static_cast<vtkIdType>(i);
    grid->InsertNextCell(VTK_VERTEX, 1, &id);
  }
  add_fields(grid->GetPointData(), point_fields, points.size(), file, "point");
  write_grid(grid, file);
}

void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& snapshots) {
  std::vector<std::pair<double, std::vector<std::string>>> parts;
  for (const auto& [t, name] : snapshots)
    parts.push_back({t, {name}});
  write_pvd(file, parts);
}

void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::vector<std::string>>>& snapshots) {
  const auto tmp = temporary_next_to(file);
  {
    std::ofstream out(tmp);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    char time[32];
    for (const auto& [t, names] : snapshots)
      for (std::size_t part = 0; part < names.size(); ++part) {
        const std::string& name = names[part];
        std::snprintf(time, sizeof time, "%.17g", t);
        std::string escaped; // file names are plain, but keep the XML valid whatever they hold
        for (char c : name) {
          if (c == '&')
            escaped += "&amp;";
          else if (c == '"')
            escaped += "&quot;";
          else if (c == '<')
            escaped += "&lt;";
          else if (c == '>')
            escaped += "&gt;";
          else
            escaped += c;
        }
        out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"" << part << "\" file=\""
            << escaped << "\"/>\n";
      }
    out << "  </Collection>\n</VTKFile>\n";
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(file.string() + ": cannot write the PVD file");
    }
  }
  commit_temporary(tmp, file);
}

} // namespace sb
