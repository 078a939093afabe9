// The consistently ordered hex cells kept in the mesh cache (cell_order_cache.hpp): a cached
// order gives the same triangulation as computing it, and a cache file whose cells do not hold
// the mesh's vertices is ignored (recomputed), not trusted. On the reduced headline plate (an
// O-grid, which gmsh does not orient consistently: the full plate's reordering takes 1.1 s).
#include "continuum/mesh_import.hpp"
#include "continuum_test_support.hpp"

#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

namespace sb::continuum {
namespace {

std::vector<unsigned int> cell_vertices(const dealii::Triangulation<3>& tria) {
  std::vector<unsigned int> v;
  for (const auto& cell : tria.active_cell_iterators())
    for (unsigned int k = 0; k < 8; ++k)
      v.push_back(cell->vertex_index(k));
  return v;
}

TEST(CellOrderCache, CachedOrderGivesTheSameMeshAndABadFileIsRecomputed) {
  const sb::Scene scene =
      sb::load_scene(std::filesystem::path(SB_SOURCE_DIR) / "cases" / "zhao2021" / "lgg_385.toml",
                     {"geometry.parameters.diameter=\"24 mm\""}, testing::cache_dir());
  const sb::Mesh mesh = testing::hex_mesh(scene);
  const std::set<std::string> separate{scene.flyer};
  const auto dir = testing::cache_dir() / "cell-order-test";
  std::filesystem::remove_all(dir);

  dealii::Triangulation<3> computed, written, read, repaired;
  bool from_cache = true;
  make_triangulation(mesh, separate, computed);
  make_triangulation(mesh, separate, written, dir, &from_cache);
  EXPECT_FALSE(from_cache); // an empty cache: computed and written
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  make_triangulation(mesh, separate, read, dir, &from_cache);
  EXPECT_TRUE(from_cache);
  const auto reference = cell_vertices(computed);
  EXPECT_EQ(cell_vertices(written), reference);
  EXPECT_EQ(cell_vertices(read), reference);

  // Give the first cached cell the second one's vertices: the check on reading must refuse it.
  {
    std::fstream f(files[0], std::ios::in | std::ios::out | std::ios::binary);
    std::uint32_t second[8];
    f.seekg(16 + 32);
    f.read(reinterpret_cast<char*>(second), 32);
    f.seekp(16);
    f.write(reinterpret_cast<const char*>(second), 32);
  }
  make_triangulation(mesh, separate, repaired, dir, &from_cache);
  EXPECT_FALSE(from_cache);
  EXPECT_EQ(cell_vertices(repaired), reference);
}

} // namespace
} // namespace sb::continuum
