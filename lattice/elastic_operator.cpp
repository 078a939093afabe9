#include "lattice/elastic_operator.hpp"

#include "lattice/strain_sweep.hpp"

namespace sb::lattice {

ElasticOperator::ElasticOperator(const Lattice& L, ShearForm form, int threads)
    : L_(L), form_(form), threads_(threads), springs_(0, L.bond_count(), LawParameters{}) {
  strain_.assign(6 * L.particle_count(), 0.0);
  hstress_.assign(6 * L.particle_count(), 0.0);
  forces_.resize(L.bond_count());
}

void ElasticOperator::apply(const double* u, double* f) {
  const bool shear = form_ != ShearForm::none;
  if (shear)
    compute_local_strains(L_.adjacency, L_.stencil, u, strain_.data(), L_.particle_count(),
                          threads_);
  BondSweepInput in;
  in.bonds = &L_.bonds;
  in.u = u;
  in.strain = shear ? strain_.data() : nullptr;
  in.threads = threads_;
  springs_.compute(in, forces_);
  gather_bond_forces(form_, L_, forces_, f, hstress_.data(), threads_);
  if (form_ == ShearForm::conservative)
    add_multibody_shear_forces(L_, hstress_.data(), f, threads_);
}

} // namespace sb::lattice
