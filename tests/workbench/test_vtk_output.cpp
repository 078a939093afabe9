// VTU / PVD output: files written by workbench/output/vtk_output.cpp are read back with VTK's own
// reader and compared with what was written (counts, cell types, body ids, field values).
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/output/vtk_output.hpp"

#include "tests/common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sb {
namespace {

vtkUnstructuredGrid* read(vtkXMLUnstructuredGridReader* reader, const std::filesystem::path& f) {
  reader->SetFileName(f.c_str());
  reader->Update();
  return reader->GetOutput();
}

const std::filesystem::path kBar =
    std::filesystem::path(SB_SOURCE_DIR) / "meshes" / "confined_bar.geo";

TEST(VtkOutput, MeshVtuReadsBackWithItsCellsAndBodies) {
  const test::TempDir dir("sb_vtk_");
  for (MeshKind kind : {MeshKind::tetrahedral, MeshKind::hexahedral}) {
    const Mesh mesh = generate_mesh(kBar, {}, 1e-3, kind, "");
    std::vector<double> z(mesh.nodes.size());
    for (size_t i = 0; i < z.size(); ++i)
      z[i] = mesh.nodes[i][2];
    const auto file = dir.path / "sub" / "mesh.vtu"; // the folder is created
    write_mesh_vtu(mesh, file, {{"z", 1, z}});
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    vtkUnstructuredGrid* grid = read(reader, file);
    ASSERT_EQ(grid->GetNumberOfPoints(), vtkIdType(mesh.nodes.size()));
    ASSERT_EQ(grid->GetNumberOfCells(), vtkIdType(mesh.n_cells()));
    const int type = kind == MeshKind::tetrahedral ? VTK_TETRA : VTK_HEXAHEDRON;
    vtkDataArray* body = grid->GetCellData()->GetArray("body");
    ASSERT_NE(body, nullptr);
    vtkDataArray* zr = grid->GetPointData()->GetArray("z");
    ASSERT_NE(zr, nullptr);
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); c += 97) {
      EXPECT_EQ(grid->GetCellType(c), type);
      EXPECT_EQ(body->GetTuple1(c), mesh.cell_body[c]);
    }
    for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); p += 31) {
      EXPECT_EQ(grid->GetPoint(p)[2], mesh.nodes[p][2]); // doubles are stored exactly
      EXPECT_EQ(zr->GetTuple1(p), z[p]);
    }
    // Every body appears, and no temporary file is left behind.
    for (size_t b = 0; b < mesh.bodies.size(); ++b)
      EXPECT_NE(std::find(mesh.cell_body.begin(), mesh.cell_body.end(), int(b)),
                mesh.cell_body.end());
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) {
      (void)e;
      ++files;
    }
    EXPECT_EQ(files, 1u);
  }
}

TEST(VtkOutput, PointsVtuCarriesScalarAndVectorFields) {
  const test::TempDir dir("sb_vtk_");
  const std::vector<Vec3> points = {{0, 0, 0}, {1e-3, 0, 0}, {0, 2e-3, 0}, {0, 0, 3e-3}};
  const std::vector<double> mass = {1, 2, 3, 4};
  std::vector<double> velocity;
  for (const auto& p : points)
    velocity.insert(velocity.end(), {p[2], p[1], -p[0]});
  const auto file = dir.path / "particles.vtu";
  write_points_vtu(file, points, {{"mass", 1, mass}, {"velocity", 3, velocity}});
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkUnstructuredGrid* grid = read(reader, file);
  ASSERT_EQ(grid->GetNumberOfPoints(), 4);
  ASSERT_EQ(grid->GetNumberOfCells(), 4);
  EXPECT_EQ(grid->GetCellType(2), VTK_VERTEX);
  vtkDataArray* m = grid->GetPointData()->GetArray("mass");
  vtkDataArray* v = grid->GetPointData()->GetArray("velocity");
  ASSERT_NE(m, nullptr);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->GetNumberOfComponents(), 3);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(m->GetTuple1(i), mass[i]);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(v->GetComponent(i, k), velocity[3 * i + k]);
  }
  // A field of the wrong length is refused with one line naming it.
  try {
    write_points_vtu(file, points, {{"mass", 1, {1, 2}}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'mass' has 2 values, expected 4 x 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(VtkOutput, PvdListsEverySnapshotWithItsTime) {
  const test::TempDir dir("sb_vtk_");
  const auto file = dir.path / "series.pvd";
  write_pvd(file, {{0.0, "s0.vtu"}, {2.5e-7, "s1.vtu"}, {1e-6, "a&b.vtu"}});
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(s.find("timestep=\"0\" group=\"\" part=\"0\" file=\"s0.vtu\""), std::string::npos);
  EXPECT_NE(s.find("file=\"a&amp;b.vtu\""), std::string::npos);
  // The times read back exactly (17 significant digits), in the order given.
  std::vector<double> times;
  const std::string key = "timestep=\"";
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + 1))
    times.push_back(std::strtod(s.c_str() + at + key.size(), nullptr));
  EXPECT_EQ(times, (std::vector<double>{0.0, 2.5e-7, 1e-6}));
}

} // namespace
} // namespace sb
