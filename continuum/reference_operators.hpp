// Test oracles and benchmark baselines for the matrix-free internal force (never used by a run):
//  - the textbook FEValues cell loop computing the same force through the same point routine
//    (evaluate_point, material_model.hpp), for any law;
//  - the assembled sparse stiffness K of linear elasticity, K_ij = int C : sym grad phi_j :
//    sym grad phi_i, whose product K u is the internal force of the elastic laws.
#pragma once

#include "continuum/material_model.hpp"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

namespace sb::continuum {

using DistributedVector = dealii::LinearAlgebra::distributed::Vector<double>;

/// f = f_int(u, v) by a loop over cells with FEValues (Gauss degree + 1 points per direction).
/// Reads the laws' states exactly as the matrix-free operator does (and commits if asked).
void fevalues_internal_force(const dealii::Mapping<3>& mapping,
                             const dealii::DoFHandler<3>& dof_handler, MaterialModel& model,
                             const DistributedVector& u, const DistributedVector& v,
                             DistributedVector& f, const ForceOptions& opt);

/// The elastic stiffness of every body whose law has Lamé parameters (elastic, rock: their
/// initial stiffness); throws sb::InputError for another law. Serial (one MPI rank) only.
class AssembledStiffness {
public:
  void assemble(const dealii::Mapping<3>& mapping, const dealii::DoFHandler<3>& dof_handler,
                const MaterialModel& model);
  void vmult(dealii::Vector<double>& dst, const dealii::Vector<double>& src) const {
    matrix_.vmult(dst, src);
  }
  std::size_t memory_bytes() const {
    return matrix_.memory_consumption() + pattern_.memory_consumption();
  }
  std::size_t n_nonzero() const { return matrix_.n_nonzero_elements(); }

private:
  dealii::SparsityPattern pattern_;
  dealii::SparseMatrix<double> matrix_;
};

/// Copies between the distributed vector and a serial one (one rank).
void copy_to_serial(const DistributedVector& from, dealii::Vector<double>& to);
void copy_from_serial(const dealii::Vector<double>& from, DistributedVector& to);

} // namespace sb::continuum
