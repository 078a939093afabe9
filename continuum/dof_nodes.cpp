#include "continuum/dof_nodes.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>

namespace sb::continuum {

void NodeTable::build(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler) {
  const auto& fe = dof_handler.get_fe();
  const unsigned int n_base = fe.base_element(0).dofs_per_cell;
  std::vector<dealii::types::global_dof_index> dof_indices(fe.dofs_per_cell);
  const auto& unit_points = fe.base_element(0).get_unit_support_points();
  nodes_.clear();
  dof_to_node_.clear();
  // A node is shared by its neighbouring cells: the first cell that holds it (in cell order)
  // gives its body; its position is mapped once.
  std::vector<bool> seen(dof_handler.n_dofs(), false);
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (cell->is_artificial()) continue;
    cell->get_dof_indices(dof_indices);
    for (unsigned int b = 0; b < n_base; ++b) {
      const auto first = dof_indices[fe.component_to_system_index(0, b)];
      if (seen[first]) continue;
      seen[first] = true;
      DofNode node;
      for (unsigned int c = 0; c < 3; ++c)
        node.dofs[c] = dof_indices[fe.component_to_system_index(c, b)];
      node.position = mapping.transform_unit_to_real_cell(cell, unit_points[b]);
      node.body = cell->material_id();
      nodes_.push_back(node);
    }
  }
  std::sort(nodes_.begin(), nodes_.end(),
            [](const DofNode& a, const DofNode& b) { return a.dofs[0] < b.dofs[0]; });
  dof_to_node_.reserve(3 * nodes_.size());
  for (unsigned int n = 0; n < nodes_.size(); ++n)
    for (unsigned int c = 0; c < 3; ++c)
      dof_to_node_.emplace_back(nodes_[n].dofs[c], n);
  std::sort(dof_to_node_.begin(), dof_to_node_.end());
}

long NodeTable::node_of_dof(dealii::types::global_dof_index dof) const {
  auto it = std::lower_bound(dof_to_node_.begin(), dof_to_node_.end(), std::make_pair(dof, 0u));
  if (it == dof_to_node_.end() || it->first != dof) return -1;
  return it->second;
}

void NodeTable::for_each_boundary_dof(
    const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
    unsigned int component,
    const std::function<bool(const Cell&, unsigned int, const Normal&)>& accept,
    const std::function<void(long, dealii::types::global_dof_index, const Normal&, const Cell&)>&
        visit) const {
  const auto& fe = dof_handler.get_fe();
  // The hex faces are planar (straight-sided cells, MappingQ1): the normal at the face centre
  // is the normal at every node of the face.
  dealii::FEFaceValues<3> fv(mapping, fe, dealii::QGauss<2>(1), dealii::update_normal_vectors);
  std::vector<dealii::types::global_dof_index> face_dofs(fe.n_dofs_per_face());
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    for (const unsigned int f : cell->face_indices()) {
      if (!cell->at_boundary(f)) continue;
      fv.reinit(cell, f);
      const Normal normal = fv.normal_vector(0);
      if (!accept(cell, f, normal)) continue;
      cell->face(f)->get_dof_indices(face_dofs);
      for (unsigned int i = 0; i < face_dofs.size(); ++i)
        if (fe.face_system_to_component_index(i).first == component)
          visit(node_of_dof(face_dofs[i]), face_dofs[i], normal, cell);
    }
  }
}

std::vector<std::pair<unsigned int, dealii::Tensor<1, 3>>>
NodeTable::boundary_normals(const dealii::Mapping<3>& mapping,
                            const dealii::DoFHandler<3>& dof_handler,
                            const std::vector<dealii::types::boundary_id>& ids) const {
  std::vector<std::pair<unsigned int, dealii::Tensor<1, 3>>> out;
  for_each_boundary_dof(
      mapping, dof_handler, 0,
      [&](const Cell& cell, unsigned int f, const Normal&) {
        return std::find(ids.begin(), ids.end(), cell->face(f)->boundary_id()) != ids.end();
      },
      [&](long node, dealii::types::global_dof_index, const Normal& normal, const Cell&) {
        if (node >= 0) out.emplace_back(static_cast<unsigned int>(node), normal);
      });
  return out;
}

} // namespace sb::continuum
