// Porosity (seed Sec. 3.4): random particle removal with a seed; the mechanisms and cut-off
// clusters it leaves go too, and the achieved porosity (all removed) is the requested one.
#include "lattice/porosity.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numeric>

#include "workbench/base/error.hpp"

namespace sb::lattice {
namespace {

TEST(Porosity, RemovesTheRequestedFractionReproduciblyAndLeavesNoMechanism) {
  const Lattice full = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  Lattice a = full, b = full, c = full;
  const PorosityReport ra = remove_random_particles(a, 0.15, 42, {1});
  const PorosityReport rb = remove_random_particles(b, 0.15, 42, {1});
  const PorosityReport rc = remove_random_particles(c, 0.15, 43, {1});
  EXPECT_EQ(ra.eligible, full.particle_count());
  // Drawn + mechanisms + detached is the rounded fraction (the draw is cut back until it is);
  // the achieved porosity counts them all.
  const std::size_t target = static_cast<std::size_t>(std::llround(0.15 * full.particle_count()));
  const std::size_t gone = ra.removed + ra.mechanisms + ra.indefinite + ra.detached;
  EXPECT_EQ(a.particle_count(), full.particle_count() - gone);
  EXPECT_NEAR(double(gone), double(target), 2.0);
  EXPECT_NEAR(ra.achieved, double(gone) / full.particle_count(), 1e-15);
  EXPECT_LE(ra.removed, target);
  // Same seed, same lattice; another seed, another one.
  EXPECT_EQ(rb.removed + rb.mechanisms + rb.detached, gone);
  EXPECT_EQ(a.particles.mesh_node, b.particles.mesh_node);
  EXPECT_NE(a.particles.mesh_node, c.particles.mesh_node);
  // Every particle left is held in 3D: at least kMinBonds bonds whose directions span it (the
  // smallest eigenvalue of their mean n n^T at least kMinBondSpan), computed here independently.
  for (std::size_t p = 0; p < a.particle_count(); ++p) {
    const int nb = a.adjacency.row[p + 1] - a.adjacency.row[p];
    EXPECT_GE(nb, kMinBonds);
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (int q = a.adjacency.row[p]; q < a.adjacency.row[p + 1]; ++q) {
      const int j = a.adjacency.neighbour[q];
      Eigen::Vector3d n;
      for (int k = 0; k < 3; ++k)
        n[k] = a.particles.position[3 * j + k] - a.particles.position[3 * p + k];
      m += n.normalized() * n.normalized().transpose() / nb;
    }
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues()[0], kMinBondSpan)
        << p;
  }
  // One bonded piece: the box is a single component.
  for (std::size_t p = 0; p < a.particle_count(); ++p)
    EXPECT_EQ(a.particles.component[p], a.particles.component[0]);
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
