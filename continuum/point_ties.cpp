#include "continuum/point_ties.hpp"

#include <deal.II/boost_adaptors/bounding_box.h>
#include <deal.II/boost_adaptors/point.h>
#include <deal.II/fe/fe.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <boost/geometry/index/rtree.hpp>

#include <iterator>
#include <limits>

namespace sb::continuum {

std::vector<PointWeights> point_weights(const dealii::Mapping<3>& mapping,
                                        const dealii::DoFHandler<3>& dof_handler,
                                        const NodeTable& nodes,
                                        const std::vector<dealii::Point<3>>& points, double reach) {
  // The cells' bounding-box tree: each point's nearest boxes are its candidate cells, and the
  // one it lies in (or least outside of, in reference coordinates) is its cell. deal.II's own
  // find_active_cell_around_point falls back to a search of every cell for a point just outside
  // the mesh, which a curved boundary meshed twice gives thousands of.
  dealii::GridTools::Cache<3> cache(dof_handler.get_triangulation(), mapping);
  const auto& tree = cache.get_cell_bounding_boxes_rtree();
  using Entry = std::pair<dealii::BoundingBox<3>, dealii::Triangulation<3>::active_cell_iterator>;
  std::vector<Entry> near;
  const dealii::FiniteElement<3>& fe = dof_handler.get_fe();
  std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
  std::vector<PointWeights> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    near.clear();
    tree.query(boost::geometry::index::nearest(points[i], 8), std::back_inserter(near));
    double best = std::numeric_limits<double>::infinity();
    dealii::Triangulation<3>::active_cell_iterator best_cell;
    dealii::Point<3> unit;
    for (const auto& [box, tria_cell] : near) {
      if (tria_cell->is_artificial()) continue;
      dealii::Point<3> x;
      try {
        x = mapping.transform_real_to_unit_cell(tria_cell, points[i]);
      } catch (const dealii::Mapping<3>::ExcTransformationFailed&) {
        continue; // far outside this cell
      }
      const double d = dealii::GeometryInfo<3>::distance_to_unit_cell(x);
      if (d < best) {
        best = d;
        best_cell = tria_cell;
        unit = x;
      }
    }
    if (!(best <= reach)) continue;
    const dealii::DoFHandler<3>::active_cell_iterator cell(
        &dof_handler.get_triangulation(), best_cell->level(), best_cell->index(), &dof_handler);
    cell->get_dof_indices(dofs);
    PointWeights& w = out[i];
    w.found = true;
    for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k) {
      if (fe.system_to_component_index(k).first != 0) continue; // one entry per node
      w.nodes.push_back(nodes.node_of_dof(dofs[k]));
      w.weights.push_back(fe.shape_value_component(k, unit, 0));
    }
  }
  return out;
}

} // namespace sb::continuum
