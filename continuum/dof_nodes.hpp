// The support points of the vector FE_Q field: one node per point with its x, y, z DoFs, its
// position, and the body and boundary faces it lies on. Rollers, contact, the instability report
// and the time loop's per-node work all go through this table instead of through cells.
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <array>
#include <functional>
#include <vector>

namespace sb::continuum {

struct DofNode {
  std::array<dealii::types::global_dof_index, 3> dofs; // x, y, z components
  dealii::Point<3> position;                           // reference configuration, m
  unsigned int body = 0;                               // material_id of a cell holding it
};

/// Every node on a locally owned or ghost cell, each once.
class NodeTable {
public:
  void build(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler);
  const std::vector<DofNode>& nodes() const { return nodes_; }
  /// Index into nodes() of the node holding `dof` (any component), or -1.
  long node_of_dof(dealii::types::global_dof_index dof) const;

  using Cell = dealii::DoFHandler<3>::active_cell_iterator;
  using Normal = dealii::Tensor<1, 3>;
  /// Walks the boundary faces of the locally owned cells: for each face that `accept(cell, face,
  /// outward unit normal)` takes, calls visit(node index or -1, dof, normal, cell) for every DoF of
  /// vector component `component` on the face.
  void for_each_boundary_dof(
      const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
      unsigned int component,
      const std::function<bool(const Cell&, unsigned int, const Normal&)>& accept,
      const std::function<void(long, dealii::types::global_dof_index, const Normal&, const Cell&)>&
          visit) const;

  /// Outward unit normals of the boundary faces with id in `ids` at each node (node index,
  /// normal), one entry per face touching the node; only faces of locally owned cells.
  std::vector<std::pair<unsigned int, dealii::Tensor<1, 3>>>
  boundary_normals(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
                   const std::vector<dealii::types::boundary_id>& ids) const;

private:
  std::vector<DofNode> nodes_;
  std::vector<std::pair<dealii::types::global_dof_index, unsigned int>> dof_to_node_; // sorted
};

} // namespace sb::continuum
