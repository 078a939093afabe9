#include "lattice/bonded_forces.hpp"

#include "lattice/strain_sweep.hpp"

namespace sb::lattice {

BondedWork::BondedWork(const Lattice& L, ShearForm form) {
  const std::size_t n = L.particle_count();
  if (form != ShearForm::none) strain.assign(6 * n, 0.0);
  if (form == ShearForm::conservative) hstress.assign(6 * n, 0.0);
  forces.resize(L.bond_count());
}

void sweep_bonds(const Lattice& L, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work) {
  in.bonds = &L.bonds;
  in.strain = nullptr;
  if (form != ShearForm::none) {
    compute_local_strains(L.adjacency, L.stencil, in.u, work.strain.data(), L.particle_count(),
                          in.threads);
    in.strain = work.strain.data();
  }
  for (BondGroup* g : groups)
    g->compute(in, work.forces);
}

void bonded_forces(const Lattice& L, ShearForm form, const std::vector<BondGroup*>& groups,
                   const BondSweepInput& in, BondedWork& work, double* force) {
  sweep_bonds(L, form, groups, in, work);
  gather_bond_forces(form, L, work.forces, force, work.hstress.data(), in.threads);
  if (form == ShearForm::conservative)
    add_multibody_shear_forces(L, work.hstress.data(), force, in.threads);
}

} // namespace sb::lattice
