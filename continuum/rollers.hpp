// Rollers: zero normal displacement on the named boundary surfaces, frictionless in-plane. Each
// roller node keeps an orthonormal set of constrained directions (one per distinct face normal:
// one on a flat face, two on an edge of a prism, three at a corner), and the time loop removes
// those components from the initial velocity and from every acceleration, so the constrained
// displacement stays exactly zero. This works for faces of any orientation, not just axis-aligned.
#pragma once

#include "continuum/dof_nodes.hpp"

#include <deal.II/lac/la_parallel_vector.h>

#include <vector>

namespace sb::continuum {

class RollerConstraints {
public:
  void build(const NodeTable& table, const dealii::Mapping<3>& mapping,
             const dealii::DoFHandler<3>& dof_handler,
             const std::vector<dealii::types::boundary_id>& roller_ids);

  /// Removes the constrained components of the locally owned roller nodes of `field`.
  void project(dealii::LinearAlgebra::distributed::Vector<double>& field) const;

  std::size_t n_nodes() const { return nodes_.size(); }

private:
  struct RollerNode {
    std::array<dealii::types::global_dof_index, 3> dofs;
    std::vector<dealii::Tensor<1, 3>> directions; // orthonormal
  };
  std::vector<RollerNode> nodes_;
};

} // namespace sb::continuum
