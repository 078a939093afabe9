// The continuum's point weights (continuum/point_ties.hpp) on the real hex mesh of the confined
// bar: the shape functions at any point of a cell sum to 1 and reproduce a linear displacement
// field exactly (the isoparametric Q1 / Q2 element is complete to first order), so the weights
// applied to u(node) = A x_node + b give A p + b at random points to round-off. That is what the
// coupling's ties need from the continuum.
#include "continuum/point_ties.hpp"
#include "continuum_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sb::continuum {
namespace {

TEST(PointTies, WeightsReproduceALinearFieldAtRandomPoints) {
  for (int degree : {1, 2}) {
    const sb::Scene scene = testing::confined_bar(testing::narrow_bar(4.0, 1.0, degree));
    auto solver = testing::set_up(scene);
    NodeTable nodes;
    nodes.build(solver->mapping(), solver->dof_handler());

    // Points spread over the specimen (marble1's front to the PMMA's back: not the flyer's gap),
    // the box shrunk a little so that each is inside.
    dealii::Point<3> lo = nodes.nodes().front().position, hi = lo;
    for (const auto& n : nodes.nodes())
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], n.position[d]);
        hi[d] = std::max(hi[d], n.position[d]);
      }
    lo[2] = scene.body("marble1").z_min;
    hi[2] = scene.body("pmma").z_max;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.05, 0.95);
    std::vector<dealii::Point<3>> points;
    for (int i = 0; i < 200; ++i) {
      dealii::Point<3> p;
      for (int d = 0; d < 3; ++d)
        p[d] = lo[d] + unit(rng) * (hi[d] - lo[d]);
      points.push_back(p);
    }
    const auto field = [](const dealii::Point<3>& x, int c) {
      const double A[3][3] = {{1e-3, 2e-3, -3e-3}, {0.5e-3, -1e-3, 4e-3}, {2e-3, 1e-3, 1.5e-3}};
      return A[c][0] * x[0] + A[c][1] * x[1] + A[c][2] * x[2] + 1e-6 * (c + 1);
    };
    const auto ties = point_weights(solver->mapping(), solver->dof_handler(), nodes, points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_TRUE(ties[i].found) << "point " << i;
      double sum = 0;
      for (double w : ties[i].weights)
        sum += w;
      EXPECT_NEAR(sum, 1.0, 1e-12);
      for (int c = 0; c < 3; ++c) {
        double u = 0;
        for (std::size_t k = 0; k < ties[i].nodes.size(); ++k) {
          ASSERT_GE(ties[i].nodes[k], 0);
          u += ties[i].weights[k] *
               field(nodes.nodes()[static_cast<std::size_t>(ties[i].nodes[k])].position, c);
        }
        // Values ~1e-5 m; round-off of sums of O(1) weights times them: 1e-12 relative.
        EXPECT_NEAR(u, field(points[i], c), 1e-12 * 1e-4) << "degree " << degree << " point " << i;
      }
    }
  }
}

} // namespace
} // namespace sb::continuum
