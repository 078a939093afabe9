#include "continuum/rollers.hpp"

#include <cmath>
#include <map>

namespace sb::continuum {

void RollerConstraints::build(const NodeTable& table, const dealii::Mapping<3>& mapping,
                              const dealii::DoFHandler<3>& dof_handler,
                              const std::vector<dealii::types::boundary_id>& roller_ids) {
  nodes_.clear();
  if (roller_ids.empty()) return;
  const auto& owned = dof_handler.locally_owned_dofs();
  // Face normals at each node, grouped: faces within 30 degrees of each other are facets of one
  // curved surface (their mean normal is the node's normal); a sharper angle is an edge of the
  // prism and constrains a second direction.
  std::map<unsigned int, std::vector<dealii::Tensor<1, 3>>> groups;
  for (const auto& [node, normal] : table.boundary_normals(mapping, dof_handler, roller_ids)) {
    if (!owned.is_element(table.nodes()[node].dofs[0])) continue;
    auto& g = groups[node];
    bool merged = false;
    for (auto& sum : g)
      if (sum * normal > std::cos(M_PI / 6) * sum.norm()) {
        sum += normal;
        merged = true;
        break;
      }
    if (!merged) g.push_back(normal);
  }
  for (auto& [node, sums] : groups) {
    std::vector<dealii::Tensor<1, 3>> dirs; // Gram-Schmidt of the group normals
    for (auto n : sums) {
      const double length = n.norm();
      for (const auto& d : dirs)
        n -= (n * d) * d;
      if (n.norm() > 0.1 * length) dirs.push_back(n / n.norm());
    }
    nodes_.push_back({table.nodes()[node].dofs, std::move(dirs)});
  }
}

void RollerConstraints::project(dealii::LinearAlgebra::distributed::Vector<double>& field) const {
  for (const auto& node : nodes_) {
    dealii::Tensor<1, 3> a;
    for (unsigned int c = 0; c < 3; ++c)
      a[c] = field[node.dofs[c]];
    for (const auto& d : node.directions)
      a -= (a * d) * d;
    for (unsigned int c = 0; c < 3; ++c)
      field[node.dofs[c]] = a[c];
  }
}

} // namespace sb::continuum
