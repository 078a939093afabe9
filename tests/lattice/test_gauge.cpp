// Numerical stress gauge (Eq. 8-9, bond_gauge.hpp) under a homogeneous strain: the plane through
// the middle of a block must read the bond-virial stress sigma_zz of the block (compression
// positive), with the slab average and with the literal half-open cut.
#include "lattice/bond_gauge.hpp"
#include "lattice/elasticity_measure.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/law_registry.hpp"
#include "lattice/rollers.hpp"
#include "lattice_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "workbench/base/error.hpp"

namespace sb::lattice {
namespace {

TEST(Gauge, ReadsTheVirialStressOfAHomogeneousCompression) {
  const Lattice L = test::box_lattice(12, 12, 12, 1.0, 40e9, 0.2, 2680);
  const BondForces f = affine_bond_forces(L, {0, 0, 0, 0, 0, 0, 0, 0, -1e-3}, 1); // eps_zz < 0
  const SymTensor virial = bond_virial_stress(L, f, interior_particles(L));
  const GaugeDefinition g{"mid", {6e-3, 6e-3, 6.1e-3}, {0, 0, 1}, 4e-3};
  std::vector<double> slab, plane, particles, plane_kind;
  BondGauges(L, {g}, L.mean_bond_length()).evaluate(L, f, slab);
  BondGauges(L, {g}, 0.0).evaluate(L, f, plane);
  BondGauges(L, {g}, L.mean_bond_length(), GaugeKind::virial).evaluate(L, f, particles);
  BondGauges(L, {g}, L.mean_bond_length(), GaugeKind::plane).evaluate(L, f, plane_kind);
  std::printf("[gauge] virial sigma_zz %.4g Pa, gauge (slab) %.4g Pa, gauge (plane) %.4g Pa, "
              "gauge (particle virial) %.4g Pa\n",
              -virial[2], slab[0], plane[0], particles[0]);
  EXPECT_EQ(plane_kind, plane); // the plane kind is the slab of thickness 0
  // The particle virial of the slab's particles over their own volumes: the same sampling as the
  // slab (its particles' bonds), 3 %. (Over A_g h instead of their volumes it read -6.4 % here:
  // the cylinder's particle count fluctuates.)
  EXPECT_NEAR(particles[0] / -virial[2], 1.0, 0.03);
  // Compression positive: the gauge reads -sigma_zz. The slab averages ~30 bonds per mm^2 over
  // the disk, a single plane fewer: 3 % and 6 % are the sampling noise of one gmsh lattice.
  EXPECT_GT(slab[0], 0);
  EXPECT_NEAR(slab[0] / -virial[2], 1.0, 0.03);
  EXPECT_NEAR(plane[0] / -virial[2], 1.0, 0.06);
}

// The force one side of a plane exerts on the other is the sum of the bonded forces on the
// particles beyond it (their forces on each other cancel in pairs). After 40 steps from random
// velocities the field is far from affine, so the conservative shear's many-body forces differ
// from the bonds' own shear spring forces: the `pair` gauge of a disk that takes in every cut bond
// reads that sum to round-off, the `spring` gauge does not. Tolerance 1e-12 of the largest
// particle force: both sides sum a few hundred pair terms (each a few times that force at most),
// so their round-off is ~1e-14 of it. The normal springs alone (the `pair` gauge with H = 0) and
// the `spring` gauge must both miss by more than 1e-4 of the sum, so the shear's share is there to
// be read (a gauge dropping or mis-signing it fails).
TEST(Gauge, ThePairForceGaugeOfAWholePlaneIsTheForceAcrossIt) {
  Lattice L = test::box_lattice(6, 6, 6, 1.0, 40e9, 0.2, 2680);
  const std::size_t n = L.particle_count();
  const double z0 = 3.1e-3;
  const GaugeDefinition g{"plane", {3e-3, 3e-3, z0}, {0, 0, 1}, 1.0}; // 1 m: every cut bond
  const BondGauges pair(L, {g}, 0.0, GaugeKind::plane, {}, GaugeForce::pair);
  const BondGauges spring(L, {g}, 0.0, GaugeKind::plane, {}, GaugeForce::spring);
  const std::vector<double> z(L.particles.position.begin(), L.particles.position.end());
  SolverSettings s;
  s.shear_form = ShearForm::conservative;
  s.contact = false; // one body: only the bonds act
  auto groups = make_bond_groups(L, {"elastic"}, {LawParameters{}});
  Solver solver(std::move(L), std::move(groups), {}, s);
  solver.start(test::random_velocities(n, 7));
  for (int k = 0; k < 40; ++k)
    solver.step();
  double across = 0, scale = 0; // z-force on the particles above the plane
  for (std::size_t p = 0; p < n; ++p) {
    scale = std::max(scale, std::abs(solver.force()[3 * p + 2]));
    if (z[3 * p + 2] > z0) across += solver.force()[3 * p + 2];
  }
  ASSERT_NE(solver.hstress(), nullptr);
  // What the summary reports: pair where asked and there is an H, spring otherwise.
  EXPECT_EQ(pair.force_read(solver.hstress()), GaugeForce::pair);
  EXPECT_EQ(pair.force_read(nullptr), GaugeForce::spring);
  EXPECT_EQ(spring.force_read(solver.hstress()), GaugeForce::spring);
  std::vector<double> by_pair, by_spring, by_normal;
  const std::vector<double> no_shear(6 * n, 0.0);
  pair.evaluate(solver.lattice(), solver.bond_forces(), by_pair, solver.hstress());
  spring.evaluate(solver.lattice(), solver.bond_forces(), by_spring, solver.hstress());
  pair.evaluate(solver.lattice(), solver.bond_forces(), by_normal, no_shear.data());
  const double area = M_PI * 1.0 * 1.0;
  std::printf("[gauge] force across z = %.1f mm: %.6g N; pair gauge x area - that %.2g N, spring "
              "%.6g N, normal springs alone %.6g N (largest particle force %.3g N)\n",
              z0 * 1e3, across, by_pair[0] * area - across, by_spring[0] * area,
              by_normal[0] * area, scale);
  EXPECT_NEAR(by_pair[0] * area, across, 1e-12 * scale);
  EXPECT_GT(std::abs(by_spring[0] * area - across), 1e-4 * std::abs(across));
  EXPECT_GT(std::abs(by_normal[0] * area - across), 1e-4 * std::abs(across));
}

TEST(Gauge, RejectsAPlaneThatCutsNoBond) {
  const Lattice L = test::box_lattice(4, 4, 4, 1.0, 40e9, 0.2, 2680);
  EXPECT_THROW(BondGauges(L, {{"out", {0, 0, 50e-3}, {0, 0, 1}, 1e-3}}, 0.0), InputError);
  EXPECT_THROW(BondGauges(L, {{"zero", {2e-3, 2e-3, 2e-3}, {0, 0, 1}, 0.0}}, 0.0), InputError);
  EXPECT_THROW(
      BondGauges(L, {{"mid", {2e-3, 2e-3, 2e-3}, {0, 0, 1}, 1e-3}}, 0.0, GaugeKind::virial),
      InputError);
}

// Rollers: the particles on a roller face get one constrained direction (its normal), those on
// an edge between two roller faces two, and projecting removes exactly those components.
TEST(Rollers, ConstrainTheNormalOfEachRollerFace) {
  const Mesh mesh = test::box_mesh(4, 4, 4, 1.0);
  const Lattice L = build_lattice(mesh, {{"block", 2680, 40e9, 0.2}}, AlphaMode::local);
  const RollerConstraints r = build_rollers(mesh, L, {"sides"});
  ASSERT_GT(r.size(), 0u);
  std::vector<double> v(3 * L.particle_count(), 1.0);
  r.project(v.data());
  int edges = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const int p = r.particle[k];
    const double* x = &L.particles.position[3 * p];
    const bool on_x = std::abs(x[0]) < 1e-9 || std::abs(x[0] - 4e-3) < 1e-9;
    const bool on_y = std::abs(x[1]) < 1e-9 || std::abs(x[1] - 4e-3) < 1e-9;
    EXPECT_EQ(r.count[k], int(on_x) + int(on_y));
    edges += on_x && on_y;
    EXPECT_NEAR(v[3 * p], on_x ? 0.0 : 1.0, 1e-12);
    EXPECT_NEAR(v[3 * p + 1], on_y ? 0.0 : 1.0, 1e-12);
    EXPECT_NEAR(v[3 * p + 2], 1.0, 1e-12); // z is free on the sides
  }
  EXPECT_GT(edges, 0);
  EXPECT_THROW(build_rollers(mesh, L, {"no_such_surface"}), InputError);
}

} // namespace
} // namespace sb::lattice
