// The lattice build on several threads (lattice_build.hpp): the boundary-face walk in chunks of
// particles whose lists are appended in order, the strain stencils per particle, the bonds'
// counting sorts; the lattice is the one-thread lattice exactly, bond for bond, including the
// bonds between bodies (their stiffness a mix of the two bodies' springs), the boundary faces and
// the strain stencils, for both alpha modes and after pores are cut; the bonds' order by
// (body, i, j) checked against its definition.
#include "lattice/lattice_build.hpp"
#include "lattice/porosity.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <tuple>

namespace sb::lattice {
namespace {

// A 6 mm cube whose upper half (cell centroids above z = 3 mm) is a second, stiffer body glued to
// the first: its interface edges are shared by tets of both.
Mesh two_body_cube() {
  Mesh mesh = test::box_mesh(6, 6, 6, 1.0);
  mesh.bodies = {{3, 1, "soft"}, {3, 2, "stiff"}};
  for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
    double z = 0;
    for (int k = 0; k < 4; ++k)
      z += 0.25 * mesh.nodes[mesh.cells[4 * c + k]][2];
    mesh.cell_body[c] = z > 3e-3 ? 1 : 0;
  }
  return mesh;
}

// Exact equality of everything the build and finalize_topology make: the same walk, in the same
// order, with the same floating-point sums.
void expect_same_lattice(const Lattice& t, const Lattice& one) {
  EXPECT_EQ(t.particles.position, one.particles.position);
  EXPECT_EQ(t.particles.mass, one.particles.mass);
  EXPECT_EQ(t.bonds.i, one.bonds.i);
  EXPECT_EQ(t.bonds.j, one.bonds.j);
  EXPECT_EQ(t.bonds.geometry, one.bonds.geometry);
  EXPECT_EQ(t.bonds.body, one.bonds.body);
  EXPECT_EQ(t.bonds.kn, one.bonds.kn);
  EXPECT_EQ(t.bonds.ks, one.bonds.ks);
  EXPECT_EQ(t.boundary.vertex, one.boundary.vertex);
  EXPECT_EQ(t.boundary.normal, one.boundary.normal);
  EXPECT_EQ(t.particles.component, one.particles.component);
  EXPECT_EQ(t.adjacency.neighbour, one.adjacency.neighbour);
  EXPECT_EQ(t.adjacency.bond, one.adjacency.bond);
  EXPECT_EQ(t.stencil.grad, one.stencil.grad);
  EXPECT_EQ(t.stencil.grad_reverse, one.stencil.grad_reverse);
  EXPECT_EQ(t.stencil.grad_sum, one.stencil.grad_sum);
  EXPECT_EQ(t.stencil.rank_deficient, one.stencil.rank_deficient);
  EXPECT_EQ(t.stencil.min_eigen_ratio, one.stencil.min_eigen_ratio);
}

TEST(ThreadedBuild, AnyThreadCountBuildsTheOneThreadLattice) {
  const Mesh mesh = two_body_cube();
  const std::vector<BodyElastic> bodies = {{"soft", 2680, 40e9, 0.2}, {"stiff", 2680, 80e9, 0.25}};
  // Local alpha (each bond's from its particles' sums) and global (each body's sum of l^2).
  for (AlphaMode alpha : {AlphaMode::local, AlphaMode::global}) {
    const Lattice one = build_lattice(mesh, bodies, alpha, nullptr, 1);
    // Bonds between the bodies exist (k_n of such a bond is a mix of the two bodies' springs: a
    // bond order or a share that depends on the thread count shows in k_n).
    std::size_t mixed = 0;
    for (std::size_t b = 0; b < one.bond_count(); ++b)
      mixed += one.particles.body[one.bonds.i[b]] != one.particles.body[one.bonds.j[b]];
    ASSERT_GT(mixed, 10u);
    for (std::size_t b = 1; b < one.bond_count(); ++b) {
      const auto key = [&](std::size_t c) {
        return std::make_tuple(one.bonds.body[c], one.bonds.i[c], one.bonds.j[c]);
      };
      ASSERT_LT(key(b - 1), key(b)) << "bond " << b;
      ASSERT_LT(one.bonds.i[b], one.bonds.j[b]);
    }
    for (int threads : {2, 3, 7}) {
      SCOPED_TRACE(threads);
      expect_same_lattice(build_lattice(mesh, bodies, alpha, nullptr, threads), one);
    }
  }
}

TEST(ThreadedBuild, PoresOnAnyThreadCountLeaveTheOneThreadLattice) {
  // keep_particles re-finalizes the topology (stencils included) on the porosity's threads.
  const Mesh mesh = two_body_cube();
  const std::vector<BodyElastic> bodies = {{"soft", 2680, 40e9, 0.2}, {"stiff", 2680, 80e9, 0.25}};
  Lattice one = build_lattice(mesh, bodies, AlphaMode::local);
  const std::size_t full = one.particle_count();
  remove_random_particles(one, 0.1, 7, {1, 1}, 1);
  ASSERT_LT(one.particle_count(), full);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    Lattice t = build_lattice(mesh, bodies, AlphaMode::local, nullptr, threads);
    remove_random_particles(t, 0.1, 7, {1, 1}, threads);
    expect_same_lattice(t, one);
  }
}

} // namespace
} // namespace sb::lattice
