// Porosity (seed Sec. 3.4): random particle removal with a seed; orphans go too; the achieved
// porosity is reported.
#include "lattice/porosity.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "workbench/error.hpp"

namespace sb::lattice {
namespace {

TEST(Porosity, RemovesTheRequestedFractionReproduciblyAndLeavesNoOrphan) {
  const Lattice full = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  Lattice a = full, b = full, c = full;
  const PorosityReport ra = remove_random_particles(a, 0.15, 42, {1});
  const PorosityReport rb = remove_random_particles(b, 0.15, 42, {1});
  const PorosityReport rc = remove_random_particles(c, 0.15, 43, {1});
  EXPECT_EQ(ra.eligible, full.particle_count());
  // The drawn count is the rounded fraction; orphans add to it.
  EXPECT_EQ(ra.removed, static_cast<std::size_t>(std::llround(0.15 * full.particle_count())));
  EXPECT_EQ(a.particle_count(), full.particle_count() - ra.removed - ra.orphans);
  EXPECT_NEAR(ra.achieved, double(ra.removed + ra.orphans) / full.particle_count(), 1e-15);
  EXPECT_GE(ra.achieved, 0.15 - 0.5 / full.particle_count());
  // Same seed, same lattice; another seed, another one.
  EXPECT_EQ(rb.removed + rb.orphans, ra.removed + ra.orphans);
  EXPECT_EQ(rc.removed, ra.removed);
  EXPECT_EQ(a.particles.mesh_node, b.particles.mesh_node);
  EXPECT_NE(a.particles.mesh_node, c.particles.mesh_node);
  // No particle without a bond, and the strain stencils were rebuilt without NaN.
  for (std::size_t p = 0; p < a.particle_count(); ++p)
    EXPECT_GT(a.adjacency.row[p + 1] - a.adjacency.row[p], 0);
  for (float g : a.stencil.grad)
    EXPECT_TRUE(std::isfinite(g));
  // The mass that is left is the mass of the particles that are left.
  const double m_full =
      std::accumulate(full.particles.mass.begin(), full.particles.mass.end(), 0.0);
  const double m_left = std::accumulate(a.particles.mass.begin(), a.particles.mass.end(), 0.0);
  EXPECT_LT(m_left, m_full * (1 - 0.15 + 0.02));
  EXPECT_GT(m_left, m_full * (1 - 0.15 - 0.05));
}

TEST(Porosity, OnlyThePorousBodiesLoseParticles) {
  const Mesh mesh = test::two_box_mesh(4, 4, 1.0, {0, 0, 5});
  const Lattice full =
      build_lattice(mesh, {{"a", 2680, 40e9, 0.2}, {"b", 2680, 40e9, 0.2}}, AlphaMode::local);
  Lattice L = full;
  remove_random_particles(L, 0.2, 1, {0, 1});
  std::size_t a_full = 0, a_left = 0;
  for (int b : full.particles.body)
    a_full += b == 0;
  for (int b : L.particles.body)
    a_left += b == 0;
  EXPECT_EQ(a_full, a_left);
  EXPECT_LT(L.particle_count(), full.particle_count());
}

TEST(Porosity, RejectsAFractionOutsideZeroToOne) {
  Lattice L = test::box_lattice(3, 3, 3, 1.0, 40e9, 0.2, 2680);
  EXPECT_THROW(remove_random_particles(L, 1.0, 1, {1}), InputError);
  EXPECT_THROW(remove_random_particles(L, -0.1, 1, {1}), InputError);
}

} // namespace
} // namespace sb::lattice
