// The patch stiffness (local_stiffness.hpp) against a second method: the principal block of the
// whole lattice's K, assembled column by column from the time loop's own force routine
// (ElasticOperator, conservative shear; K e_j = -f(e_j) exactly). Both on a PMMA-like cube
// (nu = 0.33: negative shear springs), whole and with a fifth of its particles removed.
#include "lattice/elastic_operator.hpp"
#include "lattice/lattice_topology.hpp"
#include "lattice/local_stiffness.hpp"
#include "lattice/porosity.hpp"
#include "lattice_test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <map>
#include <random>

namespace sb::lattice {
namespace {

Eigen::MatrixXd assemble(const Lattice& L) {
  const Eigen::MatrixXd K = test::assembled_stiffness(L);
  return 0.5 * (K + K.transpose());
}

// Eigenvalues of K's block over p and its bonded neighbours in the (reduced) lattice R.
Eigen::VectorXd block_eigenvalues(const Lattice& R, const Eigen::MatrixXd& K, int p) {
  std::vector<int> P{p};
  for (int q = R.adjacency.row[p]; q < R.adjacency.row[p + 1]; ++q)
    P.push_back(R.adjacency.neighbour[q]);
  const int n = 3 * static_cast<int>(P.size());
  Eigen::MatrixXd B(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      B(a, b) = K(3 * P[a / 3] + a % 3, 3 * P[b / 3] + b % 3);
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(B, Eigen::EigenvaluesOnly).eigenvalues();
}

// The stencils are stored in single precision in the operator (lattice.hpp), in double in the
// patch: eigenvalues agree to ~1e-6 of the largest, not to round-off.
constexpr double kTolerance = 1e-5;

TEST(PatchStiffness, EqualsTheAssembledStiffnessBlockWholeAndThinned) {
  const Lattice full = test::box_lattice(6, 6, 6, 1.0, 6.1e9, 0.33, 1187);
  ASSERT_LT(*std::min_element(full.bonds.ks.begin(), full.bonds.ks.end()), 0.0);
  std::vector<unsigned char> keep(full.particle_count(), 1);
  std::mt19937 rng(7);
  std::vector<unsigned char> thinned = keep;
  for (auto& k : thinned)
    k = rng() % 5 != 0; // a fifth removed
  for (const auto* mask : {&keep, &thinned}) {
    Lattice R = full;
    keep_particles(R, *mask);
    const Eigen::MatrixXd K = assemble(R);
    std::map<int, int> of_node; // mesh node -> particle of R
    for (std::size_t p = 0; p < R.particle_count(); ++p)
      of_node[R.particles.mesh_node[p]] = static_cast<int>(p);
    int compared = 0;
    for (std::size_t p = 0; p < full.particle_count(); p += 7) {
      if (!(*mask)[p]) continue;
      const PatchStiffness s = patch_stiffness(full, *mask, static_cast<int>(p));
      const Eigen::VectorXd e = block_eigenvalues(R, K, of_node.at(full.particles.mesh_node[p]));
      const double top = e(e.size() - 1);
      EXPECT_NEAR(s.lambda_min / top, e(0) / top, kTolerance) << p;
      EXPECT_NEAR(s.lambda_max / top, 1.0, kTolerance) << p;
      ++compared;
    }
    EXPECT_GT(compared, 20);
  }
}

// After porosity in a body with negative shear springs, no thinned particle's patch is
// indefinite, by the assembled K of the lattice that is left.
TEST(PatchStiffness, PorosityLeavesNoIndefinitePatchInANegativeShearBody) {
  Lattice L = test::box_lattice(10, 10, 10, 1.0, 6.1e9, 0.33, 1187);
  const PorosityReport r = remove_random_particles(L, 0.3, 3, {1});
  EXPECT_GT(r.indefinite, 0u); // this draw leaves some (a fixed, portable RNG)
  std::printf("porosity 0.3 at nu 0.33: %zu drawn, %zu mechanisms, %zu indefinite, %zu detached\n",
              r.removed, r.mechanisms, r.indefinite, r.detached);
  const Eigen::MatrixXd K = assemble(L);
  for (std::size_t p = 0; p < L.particle_count(); ++p) {
    if (L.adjacency.row[p + 1] - L.adjacency.row[p] > kThinnedBonds) continue;
    const Eigen::VectorXd e = block_eigenvalues(L, K, static_cast<int>(p));
    EXPECT_GE(e(0) / e(e.size() - 1), -kTolerance) << p; // none negative (margin: above 0)
  }
}

} // namespace
} // namespace sb::lattice
