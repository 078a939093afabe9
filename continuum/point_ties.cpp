#include "continuum/point_ties.hpp"

#include <deal.II/fe/fe.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

namespace sb::continuum {

std::vector<PointWeights> point_weights(const dealii::Mapping<3>& mapping,
                                        const dealii::DoFHandler<3>& dof_handler,
                                        const NodeTable& nodes,
                                        const std::vector<dealii::Point<3>>& points) {
  // The cache keeps the triangulation's bounding-box tree: one search per point, not a sweep.
  dealii::GridTools::Cache<3> cache(dof_handler.get_triangulation(), mapping);
  const dealii::FiniteElement<3>& fe = dof_handler.get_fe();
  std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
  std::vector<PointWeights> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto found = dealii::GridTools::find_active_cell_around_point(cache, points[i]);
    if (found.first == dof_handler.get_triangulation().end() || found.first->is_artificial())
      continue;
    const dealii::DoFHandler<3>::active_cell_iterator cell(
        &dof_handler.get_triangulation(), found.first->level(), found.first->index(), &dof_handler);
    cell->get_dof_indices(dofs);
    PointWeights& w = out[i];
    w.found = true;
    for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k) {
      if (fe.system_to_component_index(k).first != 0) continue; // one entry per node
      w.nodes.push_back(nodes.node_of_dof(dofs[k]));
      w.weights.push_back(fe.shape_value_component(k, found.second, 0));
    }
  }
  return out;
}

} // namespace sb::continuum
