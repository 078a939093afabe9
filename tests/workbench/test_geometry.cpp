// Geometry import: the meshes of meshes/*.geo against the exact volumes, planes and areas of the
// layered cylinder / prism, conformity of the specimen stack, parameter overrides, the mesh cache
// and the errors for bad input.
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/geometry/mesh_cache.hpp"

#include "tests/common/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>

namespace sb {
namespace {

const std::filesystem::path kMeshes = std::filesystem::path(SB_SOURCE_DIR) / "meshes";
const std::filesystem::path kPlate = kMeshes / "plate_impact.geo";
const std::filesystem::path kBar = kMeshes / "confined_bar.geo";
constexpr double kPi = 3.14159265358979323846;
constexpr double mm = 1e-3;

// The documented defaults of both files (mm): flyer 5, marble 2 + 6, PMMA 12, gap 0.5.
constexpr double kFlyer = 5, kMarble1 = 2, kMarble2 = 6, kPmma = 12, kGap = 0.5;
constexpr double kDiameter = 74, kWidth = 6;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::set<std::string> group_names(const Mesh& mesh) {
  std::set<std::string> names;
  for (const auto& g : mesh.bodies)
    names.insert("3:" + g.name);
  for (const auto& g : mesh.surfaces)
    names.insert("2:" + g.name);
  return names;
}

// Nodes of the cells of one body.
std::set<int> body_nodes(const Mesh& mesh, const std::string& body) {
  const int b = mesh.body_index(body), n = mesh.nodes_per_cell();
  std::set<int> nodes;
  for (size_t c = 0; c < mesh.n_cells(); ++c)
    if (mesh.cell_body[c] == b) nodes.insert(&mesh.cells[c * n], &mesh.cells[(c + 1) * n]);
  return nodes;
}

std::set<int> surface_nodes(const Mesh& mesh, const std::string& surface) {
  const int s = mesh.surface_index(surface), n = mesh.nodes_per_face();
  std::set<int> nodes;
  for (size_t f = 0; f < mesh.face_surface.size(); ++f)
    if (mesh.face_surface[f] == s) nodes.insert(&mesh.faces[f * n], &mesh.faces[(f + 1) * n]);
  return nodes;
}

// The plate-impact meshes at h = 2 mm, each made once per test process (tet about 1.5 s,
// hex 0.2 s); only the kind a test uses is made.
class PlateImpact : public ::testing::TestWithParam<MeshKind> {
protected:
  static const Mesh& tet() {
    static const Mesh m = generate_mesh(kPlate, {}, 2 * mm, MeshKind::tetrahedral, "");
    return m;
  }
  static const Mesh& hex() {
    static const Mesh m = generate_mesh(kPlate, {}, 2 * mm, MeshKind::hexahedral, "");
    return m;
  }
  static const Mesh& mesh(MeshKind kind) { return kind == MeshKind::tetrahedral ? tet() : hex(); }
};

// Volumes of the layered cylinder. The mesh's boundary is a polyhedron whose vertices lie on the
// cylinder, so (the cylinder being convex) its volume is at most the exact one, short by the
// faceting of the circle: an inscribed polygon with chords c <= h loses a relative area
// 1 - sin(2 pi / n) n / (2 pi) ~ c^2 / (6 R^2) (R = 37, h = 2: 4.9e-4). gmsh's chords can be a
// little longer than h, hence the factor 1.5; the bound is well inside the 1 %.
TEST_P(PlateImpact, VolumeOfEveryBodyIsTheCylinderVolume) {
  const Mesh& m = mesh(GetParam());
  const double h = 2, radius = kDiameter / 2;
  const double faceting = 1.5 * h * h / (6 * radius * radius);
  const std::map<std::string, double> thickness = {
      {"flyer", kFlyer}, {"marble1", kMarble1}, {"marble2", kMarble2}, {"pmma", kPmma}};
  ASSERT_EQ(m.bodies.size(), thickness.size());
  for (const auto& [name, t] : thickness) {
    const int b = m.body_index(name);
    ASSERT_GE(b, 0) << name;
    const double exact = kPi * radius * radius * t * mm * mm * mm;
    const double deficit = (exact - body_volume(m, b)) / exact;
    EXPECT_GE(deficit, -1e-12) << name;
    EXPECT_LE(deficit, faceting) << name;
  }
  // Each gauge disk has the area of the circle, less the same faceting.
  for (const char* s : {"gauge_plane_1", "gauge_plane_2", "impact_face", "specimen_front"}) {
    const double exact = kPi * radius * radius * mm * mm;
    const double deficit = (exact - surface_area(m, m.surface_index(s))) / exact;
    EXPECT_GE(deficit, -1e-12) << s;
    EXPECT_LE(deficit, faceting) << s;
  }
}

// Gauge planes at the layer interfaces, normal +z, radius the cylinder's: the nearest chord of a
// circle of radius R with chord length c <= h lies c^2 / (8 R) inside it (x 1.5, as above); the
// centroid of a symmetric polygon is on the axis up to the mesh's asymmetry (< 1e-3 mm here).
TEST_P(PlateImpact, GaugePlanesAreAtTheInterfaces) {
  const Mesh& m = mesh(GetParam());
  const double h = 2, radius = kDiameter / 2;
  const std::map<std::string, double> z = {{"gauge_plane_1", kMarble1},
                                           {"gauge_plane_2", kMarble1 + kMarble2},
                                           {"impact_face", -kGap},
                                           {"specimen_front", 0}};
  ASSERT_EQ(m.planes.size(), m.surfaces.size());
  for (const auto& [name, z_mm] : z) {
    const GaugePlane& p = m.planes.at(m.surface_index(name));
    EXPECT_EQ(p.surface, name);
    EXPECT_NEAR(p.center[2], z_mm * mm, 1e-12) << name;
    EXPECT_NEAR(std::hypot(p.center[0], p.center[1]), 0, 1e-3 * mm) << name;
    EXPECT_NEAR(p.normal[2], 1, 1e-12) << name;
    EXPECT_LE(p.extent_radius, radius * mm);
    EXPECT_GE(p.extent_radius, (radius - 1.5 * h * h / (8 * radius) - 1e-3) * mm) << name;
  }
}

// The specimen layers share nodes at their interfaces (conforming); the flyer shares none.
TEST_P(PlateImpact, SpecimenStackIsConformingAndTheFlyerIsSeparate) {
  const Mesh& m = mesh(GetParam());
  const auto flyer = body_nodes(m, "flyer"), marble1 = body_nodes(m, "marble1");
  const auto marble2 = body_nodes(m, "marble2"), pmma = body_nodes(m, "pmma");
  for (const auto& [plane, below, above] :
       {std::tuple{"gauge_plane_1", &marble1, &marble2}, {"gauge_plane_2", &marble2, &pmma}}) {
    const auto nodes = surface_nodes(m, plane);
    ASSERT_FALSE(nodes.empty());
    for (int n : nodes) {
      ASSERT_TRUE(below->count(n) && above->count(n)) << plane << " node " << n;
    }
  }
  for (const auto* specimen : {&marble1, &marble2, &pmma})
    for (int n : flyer)
      ASSERT_EQ(specimen->count(n), 0u) << "flyer node " << n;
  // Every node is used by a cell (the import keeps no stray nodes).
  std::vector<bool> used(m.nodes.size(), false);
  for (int n : m.cells)
    used.at(n) = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

INSTANTIATE_TEST_SUITE_P(BothKinds, PlateImpact,
                         ::testing::Values(MeshKind::tetrahedral, MeshKind::hexahedral),
                         [](const ::testing::TestParamInfo<MeshKind>& info) {
                           return info.param == MeshKind::tetrahedral ? "tet" : "hex";
                         });

TEST(Geometry, TetAndHexMeshesHaveTheSamePhysicalGroups) {
  for (const auto& [geo, h] : {std::pair{kBar, 1.0}, {kPlate, 4.0}}) {
    const Mesh tet = generate_mesh(geo, {}, h * mm, MeshKind::tetrahedral, "");
    const Mesh hex = generate_mesh(geo, {}, h * mm, MeshKind::hexahedral, "");
    EXPECT_EQ(group_names(tet), group_names(hex)) << geo;
    EXPECT_EQ(tet.cells.size(), 4 * tet.n_cells());
    EXPECT_EQ(hex.cells.size(), 8 * hex.n_cells());
    EXPECT_EQ(tet.faces.size(), 3 * tet.face_surface.size());
    EXPECT_EQ(hex.faces.size(), 4 * hex.face_surface.size());
  }
}

// The confined bar: a prism has flat faces, so every volume and area is exact (to rounding);
// 1e-9 relative is far below the 1 % the issue asks and far above double rounding.
TEST(Geometry, ConfinedBarVolumesAndLateralAreaAreExact) {
  for (MeshKind kind : {MeshKind::tetrahedral, MeshKind::hexahedral}) {
    const Mesh m = generate_mesh(kBar, {}, 1 * mm, kind, "");
    const double area = kWidth * kWidth * mm * mm;
    for (const auto& [name, t] : std::map<std::string, double>{
             {"flyer", kFlyer}, {"marble1", kMarble1}, {"marble2", kMarble2}, {"pmma", kPmma}})
      EXPECT_NEAR(body_volume(m, m.body_index(name)) / (area * t * mm), 1, 1e-9) << name;
    const double lateral = 4 * kWidth * (kFlyer + kMarble1 + kMarble2 + kPmma) * mm * mm;
    EXPECT_NEAR(surface_area(m, m.surface_index("lateral")) / lateral, 1, 1e-9);
    const GaugePlane& g2 = m.planes.at(m.surface_index("gauge_plane_2"));
    EXPECT_NEAR(g2.center[2], (kMarble1 + kMarble2) * mm, 1e-12);
    EXPECT_NEAR(g2.normal[2], 1, 1e-12);
    EXPECT_NEAR(g2.extent_radius, kWidth / 2 * mm, 1e-12); // inscribed disk of the square
    if (kind == MeshKind::hexahedral) { // structured: (w/h)^2 columns of sum(t/h) layers
      EXPECT_EQ(m.n_cells(), size_t(6 * 6 * (5 + 2 + 6 + 12)));
    }
  }
}

TEST(Geometry, ParameterOverrideMovesTheGaugePlane) {
  const Mesh m = generate_mesh(kBar, {{"marble2_thickness", 4}, {"flyer_width", 4}}, 1 * mm,
                               MeshKind::hexahedral, "");
  const GaugePlane& g2 = m.planes.at(m.surface_index("gauge_plane_2"));
  EXPECT_NEAR(g2.center[2], (kMarble1 + 4) * mm, 1e-12);
  const double area = kWidth * kWidth * mm * mm;
  EXPECT_NEAR(body_volume(m, m.body_index("marble2")), area * 4 * mm, 1e-9 * area * mm);
  EXPECT_NEAR(body_volume(m, m.body_index("pmma")), area * kPmma * mm, 1e-9 * area * mm);
  EXPECT_NEAR(body_volume(m, m.body_index("flyer")), 16 * mm * mm * kFlyer * mm, 1e-18);
  // A second call without overrides is back at the defaults (gmsh state does not leak).
  const Mesh d = generate_mesh(kBar, {}, 1 * mm, MeshKind::hexahedral, "");
  EXPECT_NEAR(d.planes.at(d.surface_index("gauge_plane_2")).center[2], (kMarble1 + kMarble2) * mm,
              1e-12);
}

TEST(Geometry, FlyerDiameterOverrideChangesOnlyTheFlyer) {
  const Mesh m = generate_mesh(kPlate, {{"diameter", 20}, {"flyer_diameter", 10}}, 2 * mm,
                               MeshKind::hexahedral, "");
  const double faceting = 1.5 * 4.0 / (6 * 5 * 5); // c^2 / (6 R^2) at R = 5 mm, see above
  const double flyer = kPi * 5 * 5 * kFlyer * 1e-9, pmma = kPi * 10 * 10 * kPmma * 1e-9;
  EXPECT_NEAR(body_volume(m, m.body_index("flyer")) / flyer, 1, faceting);
  EXPECT_NEAR(body_volume(m, m.body_index("pmma")) / pmma, 1, faceting);
  EXPECT_LT(m.planes.at(m.surface_index("impact_face")).extent_radius, 5 * mm);
  EXPECT_GT(m.planes.at(m.surface_index("specimen_front")).extent_radius, 9 * mm);
}

TEST(Geometry, CacheHitReturnsTheStoredMeshWithoutMeshing) {
  const test::TempDir dir("sb_geometry_");
  const Mesh first = generate_mesh(kBar, {{"gap", 1}}, 1 * mm, MeshKind::tetrahedral, dir.path);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir.path))
    files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  const auto second = generate_mesh(kBar, {{"gap", 1}}, 1 * mm, MeshKind::tetrahedral, dir.path);
  EXPECT_EQ(second.nodes, first.nodes);
  EXPECT_EQ(second.cells, first.cells);
  EXPECT_EQ(second.cell_body, first.cell_body);
  EXPECT_EQ(second.faces, first.faces);
  EXPECT_EQ(second.face_surface, first.face_surface);
  EXPECT_EQ(group_names(second), group_names(first));
  ASSERT_EQ(second.planes.size(), first.planes.size());
  for (size_t i = 0; i < first.planes.size(); ++i) {
    EXPECT_EQ(second.planes[i].center, first.planes[i].center);
    EXPECT_EQ(second.planes[i].extent_radius, first.planes[i].extent_radius);
  }
  // Proof that a hit does not run gmsh: a marked cache file comes back marked.
  Mesh marked = first;
  marked.nodes[0][0] = 123.0;
  write_mesh_cache(files[0], marked);
  const auto third = generate_mesh(kBar, {{"gap", 1}}, 1 * mm, MeshKind::tetrahedral, dir.path);
  EXPECT_EQ(third.nodes[0][0], 123.0);
  // Another parameter value, size or kind is another key.
  generate_mesh(kBar, {{"gap", 2}}, 1 * mm, MeshKind::tetrahedral, dir.path);
  generate_mesh(kBar, {{"gap", 1}}, 2 * mm, MeshKind::tetrahedral, dir.path);
  generate_mesh(kBar, {{"gap", 1}}, 1 * mm, MeshKind::hexahedral, dir.path);
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path))
    n += e.is_regular_file();
  EXPECT_EQ(n, 4u);
  // A damaged cache file is not returned: the mesh is made again.
  std::filesystem::resize_file(files[0], std::filesystem::file_size(files[0]) / 2);
  EXPECT_FALSE(read_mesh_cache(files[0]).has_value());
  const auto fourth = generate_mesh(kBar, {{"gap", 1}}, 1 * mm, MeshKind::tetrahedral, dir.path);
  EXPECT_EQ(fourth.nodes, first.nodes);
}

// Realizations (mesh_realization.hpp): a seed gives another lattice of the same size (other
// positions, the same count within 2 %: the "statistically equivalent"), the same seed
// gives the same lattice bit for bit, and every surface stays where the geometry puts it.
TEST(Geometry, RealizationsAreOtherLatticesOfTheSameSizeAndReproduce) {
  const Mesh r0 = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, "", 0);
  const Mesh r1 = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, "", 1);
  const Mesh r1_again = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, "", 1);
  const Mesh r2 = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, "", 2);
  EXPECT_EQ(r1_again.nodes, r1.nodes);
  EXPECT_EQ(r1_again.cells, r1.cells);
  EXPECT_NE(r1.nodes, r2.nodes);
  EXPECT_NE(r1.nodes, r0.nodes);
  const double n1 = static_cast<double>(r1.nodes.size()), n2 = static_cast<double>(r2.nodes.size());
  EXPECT_NEAR(n2 / n1, 1.0, 0.02);
  // Interior nodes differ, not just the moved surface nodes: count nodes of r2 with a node of r1
  // closer than 1 um (a node that gmsh placed the same in both).
  std::size_t shared = 0;
  for (const Vec3& a : r2.nodes)
    for (const Vec3& b : r1.nodes)
      if (std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 1e-6) {
        ++shared;
        break;
      }
  EXPECT_LT(static_cast<double>(shared) / n2, 0.5) << shared << " of " << n2 << " nodes shared";
  // The gauge plane is still the plane z = 2 mm (nodes moved within it), volumes are exact.
  for (const Mesh* m : {&r1, &r2}) {
    const int s = m->surface_index("gauge_plane_1");
    for (std::size_t f = 0; f < m->face_surface.size(); ++f)
      if (m->face_surface[f] == s) {
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(m->nodes[m->faces[3 * f + k]][2], 2 * mm, 1e-15);
      }
    for (std::size_t b = 0; b < m->bodies.size(); ++b)
      EXPECT_NEAR(body_volume(*m, static_cast<int>(b)) / body_volume(r0, static_cast<int>(b)), 1,
                  1e-12);
  }
  // A realization is part of the cache key, and hexahedra have none.
  const test::TempDir dir("sb_geometry_");
  const Mesh c1 = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, dir.path, 1);
  const Mesh c2 = generate_mesh(kBar, {}, 1 * mm, MeshKind::tetrahedral, dir.path, 2);
  EXPECT_EQ(c1.nodes, r1.nodes);
  EXPECT_EQ(c2.nodes, r2.nodes);
  EXPECT_THROW(generate_mesh(kBar, {}, 1 * mm, MeshKind::hexahedral, "", 1), InputError);
}

TEST(Geometry, ParameterNamesAreTheDefineConstants) {
  using V = std::vector<std::string>;
  EXPECT_EQ(geometry_parameter_names(kPlate),
            (V{"flyer_thickness", "marble1_thickness", "marble2_thickness", "pmma_thickness",
               "diameter", "gap", "h", "kind", "flyer_diameter"}));
  EXPECT_EQ(geometry_parameter_names(kBar),
            (V{"flyer_thickness", "marble1_thickness", "marble2_thickness", "pmma_thickness",
               "width", "gap", "h", "kind", "flyer_width"}));
}

TEST(Geometry, BadInputIsOneClearLine) {
  const auto missing = kMeshes / "no_such_file.geo";
  std::string e = error_of([&] { geometry_parameter_names(missing); });
  EXPECT_NE(e.find("no_such_file.geo: geometry file not found"), std::string::npos) << e;
  e = error_of([&] { generate_mesh(missing, {}, 1 * mm, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("no_such_file.geo: geometry file not found"), std::string::npos) << e;
  e = error_of([&] { generate_mesh(kBar, {{"widht", 5}}, 1 * mm, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("unknown geometry parameter 'widht'"), std::string::npos) << e;
  EXPECT_NE(e.find("width"), std::string::npos) << e; // lists what the file defines
  e = error_of([&] { generate_mesh(kBar, {{"h", 2}}, 1 * mm, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("'h' is set by the method's mesh size"), std::string::npos) << e;
  e = error_of([&] { generate_mesh(kBar, {}, -1, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("expected a positive length"), std::string::npos) << e;

  const test::TempDir dir("sb_geometry_");
  const std::string header = "DefineConstant[ h = {1, Name \"P/h\"}, kind = {0, Name \"P/k\"} ];\n";
  // A volume in no physical group.
  const auto unnamed = dir.path / "unnamed.geo";
  std::ofstream(unnamed) << header << "Point(1) = {0,0,0,h}; Point(2) = {1,0,0,h};\n"
                         << "Line(1) = {1,2};\n"
                         << "e[] = Extrude {0,1,0} { Curve{1}; };\n"
                         << "v[] = Extrude {0,0,1} { Surface{e[1]}; };\n";
  e = error_of([&] { generate_mesh(unnamed, {}, 0.5 * mm, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("unnamed.geo: volume 1 is in 0 physical volumes"), std::string::npos) << e;
  // A syntax error: gmsh's own message, prefixed by the file.
  const auto broken = dir.path / "broken.geo";
  std::ofstream(broken) << header << "Point(1) = {0,0,0,h\n";
  e = error_of([&] { generate_mesh(broken, {}, 0.5 * mm, MeshKind::tetrahedral, ""); });
  EXPECT_NE(e.find("broken.geo: gmsh failed to read the geometry"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // A hexahedral mesh of a volume that is not extruded with Recombine is refused.
  const auto not_hex = dir.path / "not_hex.geo";
  std::ofstream(not_hex)
      << header << "Point(1) = {0,0,0,h}; Point(2) = {1,0,0,h};\nLine(1) = {1,2};\n"
      << "e[] = Extrude {0,1,0} { Curve{1}; };\nv[] = Extrude {0,0,1} { Surface{e[1]}; };\n"
      << "Physical Volume(\"cube\") = {v[1]};\n";
  e = error_of([&] { generate_mesh(not_hex, {}, 0.5 * mm, MeshKind::hexahedral, ""); });
  EXPECT_NE(e.find("the hexahedral mesh of volume 1 contains gmsh element type 4"),
            std::string::npos)
      << e;
}

// Measures on hand-made cells against closed forms.
TEST(Geometry, HexVolumeIsExactForAFrustumAndTetVolumeForASimplex) {
  Mesh hex;
  hex.kind = MeshKind::hexahedral;
  // Square frustum: 2 x 2 base at z = 0, 1 x 1 top at z = 1 (all faces planar, the trilinear map
  // is the frustum): V = (A1 + A2 + sqrt(A1 A2)) h / 3 = (4 + 1 + 2) / 3.
  hex.nodes = {{-1, -1, 0},     {1, -1, 0},     {1, 1, 0},     {-1, 1, 0},
               {-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}};
  hex.cells = {0, 1, 2, 3, 4, 5, 6, 7};
  hex.cell_body = {0};
  EXPECT_NEAR(body_volume(hex, 0), 7.0 / 3.0, 1e-14);
  Mesh tet;
  tet.nodes = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4}};
  tet.cells = {0, 1, 2, 3};
  tet.cell_body = {0};
  EXPECT_NEAR(body_volume(tet, 0), 2.0 * 3.0 * 4.0 / 6.0, 1e-14);
}

// A tilted planar patch z = 0.5 x: the fitted normal is (-0.5, 0, 1)/|.| (oriented +z), the area
// that of the square's projection divided by n_z, the inscribed radius half the short side.
TEST(Geometry, PlaneFitOfATiltedSquare) {
  Mesh m;
  m.kind = MeshKind::tetrahedral;
  auto z = [](double x) { return 0.5 * x; };
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      m.nodes.push_back({i * 0.5, j * 0.5, z(i * 0.5)});
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
      m.faces.insert(m.faces.end(), {a, b, c, a, c, d});
      m.face_surface.insert(m.face_surface.end(), {0, 0});
    }
  m.surfaces = {{2, 1, "tilted"}};
  const GaugePlane p = fit_gauge_plane(m, 0);
  const double n = std::sqrt(1.25);
  EXPECT_NEAR(p.normal[0], -0.5 / n, 1e-12);
  EXPECT_NEAR(p.normal[1], 0, 1e-12);
  EXPECT_NEAR(p.normal[2], 1 / n, 1e-12);
  EXPECT_NEAR(p.center[0], 1, 1e-12);
  EXPECT_NEAR(p.center[1], 1, 1e-12);
  EXPECT_NEAR(p.center[2], 0.5, 1e-12);
  EXPECT_NEAR(surface_area(m, 0), 2 * 2 * n, 1e-12);
  EXPECT_NEAR(p.extent_radius, 1, 1e-12); // centre to the edges y = 0, y = 2
}

// h = V / A_max of a hexahedron: a 1 x 2 x 3 box has V = 6 and largest face 2 x 3 = 6, so h = 1;
// a cube of side 2 has h = 2 (the continuum's h / c step estimate uses this length).
TEST(Geometry, HexCellSizeIsVolumeOverTheLargestFace) {
  for (const Vec3 side : {Vec3{1, 2, 3}, Vec3{2, 2, 2}}) {
    Mesh m;
    m.kind = MeshKind::hexahedral;
    const double a = side[0], b = side[1], c = side[2];
    m.nodes = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0},
               {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
    m.cells = {0, 1, 2, 3, 4, 5, 6, 7};
    m.cell_body = {0};
    const double expected = a * b * c / std::max({a * b, b * c, a * c});
    EXPECT_NEAR(hex_cell_size(m, 0), expected, 1e-14 * expected);
  }
}

} // namespace
} // namespace sb
