// The continuum's field at given points as weights on its nodes: for each point, the cell around
// it and the values there of the cell's shape functions, so that u(p) = sum_k w_k u(node_k) for
// every component (the vector FE_Q has the same scalar shape function per component). The
// coupling ties each lattice particle in the overlap to the continuum this way
// (coupling/bridging_domain.hpp: Tie).
#pragma once

#include "continuum/dof_nodes.hpp"

#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <vector>

namespace sb::continuum {

struct PointWeights {
  bool found = false;          // the point lies in a locally owned or ghost cell
  std::vector<long> nodes;     // indices into the NodeTable
  std::vector<double> weights; // the shape functions at the point, summing to 1
};

/// One entry per point, in order. `reach`: how far outside a cell a point may lie and still be
/// given that cell's shape functions (extrapolated), in the cell's reference coordinates; a
/// curved boundary meshed twice leaves some of one mesh's boundary nodes just outside the other's
/// cells.
std::vector<PointWeights> point_weights(const dealii::Mapping<3>& mapping,
                                        const dealii::DoFHandler<3>& dof_handler,
                                        const NodeTable& nodes,
                                        const std::vector<dealii::Point<3>>& points,
                                        double reach = 1e-10);

} // namespace sb::continuum
