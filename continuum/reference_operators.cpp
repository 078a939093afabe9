#include "continuum/reference_operators.hpp"

#include "workbench/base/error.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <type_traits>

namespace sb::continuum {

namespace {
template <class Law, class = void> struct has_lame : std::false_type {};
template <class Law>
struct has_lame<Law, std::void_t<decltype(std::declval<Law>().lame)>> : std::true_type {};
} // namespace

void fevalues_internal_force(const dealii::Mapping<3>& mapping,
                             const dealii::DoFHandler<3>& dof_handler, MaterialModel& model,
                             const DistributedVector& u, const DistributedVector& v,
                             DistributedVector& f, const ForceOptions& opt) {
  const auto& fe = dof_handler.get_fe();
  const dealii::QGauss<3> quadrature(fe.degree + 1);
  dealii::FEValues<3> fv(mapping, fe, quadrature,
                         dealii::update_gradients | dealii::update_JxW_values);
  const dealii::FEValuesExtractors::Vector displacement(0);
  const unsigned int n_q = quadrature.size(), n_dofs = fe.dofs_per_cell;
  std::vector<dealii::Tensor<2, 3>> grad_u(n_q), grad_v(n_q);
  std::vector<dealii::types::global_dof_index> dofs(n_dofs);
  dealii::Vector<double> local(n_dofs);
  u.update_ghost_values();
  v.update_ghost_values();
  f = 0;
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv[displacement].get_function_gradients(u, grad_u);
    fv[displacement].get_function_gradients(v, grad_v);
    const unsigned int c = cell->active_cell_index();
    local = 0;
    std::visit(
        [&](auto& m) {
          using Law = typename std::decay_t<decltype(m)>::LawType;
          typename Law::State none{}, scratch{};
          for (unsigned int q = 0; q < n_q; ++q) {
            const typename Law::State* old = &none;
            typename Law::State* updated = &scratch;
            if constexpr (Law::has_state) {
              old = &m.states[model.state_offset(c) + q];
              if (opt.commit) updated = &m.states[model.state_offset(c) + q];
            }
            const typename Law::State old_copy = *old; // old and updated may alias
            const PointStress ps =
                evaluate_point(m.law, old_copy, *updated, grad_u[q], dealii::trace(grad_v[q]),
                               model.cell_length(c), model.viscosity(), opt);
            const dealii::Tensor<2, 3> sigma = ps.total();
            for (unsigned int i = 0; i < n_dofs; ++i)
              local(i) +=
                  dealii::scalar_product(sigma, fv[displacement].gradient(i, q)) * fv.JxW(q);
          }
        },
        model.bodies()[cell->material_id()]);
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      f(dofs[i]) += local(i);
  }
  f.compress(dealii::VectorOperation::add);
  u.zero_out_ghost_values();
  v.zero_out_ghost_values();
}

void AssembledStiffness::assemble(const dealii::Mapping<3>& mapping,
                                  const dealii::DoFHandler<3>& dof_handler,
                                  const MaterialModel& model) {
  if (dealii::Utilities::MPI::n_mpi_processes(dof_handler.get_communicator()) > 1)
    throw sb::InputError("AssembledStiffness: serial (one MPI rank) only");
  dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
  dealii::DoFTools::make_sparsity_pattern(dof_handler, dsp);
  pattern_.copy_from(dsp);
  matrix_.reinit(pattern_);
  const auto& fe = dof_handler.get_fe();
  const dealii::QGauss<3> quadrature(fe.degree + 1);
  dealii::FEValues<3> fv(mapping, fe, quadrature,
                         dealii::update_gradients | dealii::update_JxW_values);
  const dealii::FEValuesExtractors::Vector displacement(0);
  const unsigned int n_dofs = fe.dofs_per_cell;
  dealii::FullMatrix<double> local(n_dofs, n_dofs);
  std::vector<dealii::types::global_dof_index> dofs(n_dofs);
  std::vector<Sym2> sym_grad(n_dofs);
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    const Lame lame = std::visit(
        [](const auto& m) {
          using Law = typename std::decay_t<decltype(m)>::LawType;
          if constexpr (has_lame<Law>::value)
            return m.law.lame;
          else
            throw sb::InputError(std::string("AssembledStiffness: law '") + Law::name +
                                 "' has no constant elastic stiffness");
          return Lame{};
        },
        model.bodies()[cell->material_id()]);
    fv.reinit(cell);
    local = 0;
    for (unsigned int q = 0; q < quadrature.size(); ++q) {
      for (unsigned int i = 0; i < n_dofs; ++i)
        sym_grad[i] = fv[displacement].symmetric_gradient(i, q);
      for (unsigned int i = 0; i < n_dofs; ++i) {
        const Sym2 si = hooke(lame, sym_grad[i]);
        for (unsigned int j = 0; j < n_dofs; ++j)
          local(i, j) += (si * sym_grad[j]) * fv.JxW(q);
      }
    }
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n_dofs; ++i)
      for (unsigned int j = 0; j < n_dofs; ++j)
        matrix_.add(dofs[i], dofs[j], local(i, j));
  }
}

void copy_to_serial(const DistributedVector& from, dealii::Vector<double>& to) {
  to.reinit(from.size());
  for (const auto i : from.locally_owned_elements())
    to(i) = from(i);
}

void copy_from_serial(const dealii::Vector<double>& from, DistributedVector& to) {
  for (const auto i : to.locally_owned_elements())
    to(i) = from(i);
}

} // namespace sb::continuum
