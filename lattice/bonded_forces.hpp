// The bonded part of the lattice force, one pipeline for the time loop (Solver), the linear
// operator (ElasticOperator) and the elasticity measurement:
//   local strains (with shear springs) -> each bond group's sweep (f_n, f_s per bond)
//   -> gather per particle -> conservative multi-body shear.
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"

#include <vector>

namespace sb::lattice {

/// Work arrays of the pipeline, sized for a lattice and a shear form.
struct BondedWork {
  std::vector<double> strain;  // 6 per particle (shear springs only)
  std::vector<double> hstress; // 6 per particle (conservative shear only)
  BondForces forces;           // f_n, f_s per bond
  BondedWork() = default;
  BondedWork(const Lattice& lattice, ShearForm form);
};

/// Local strains at in.u (with shear springs), then every group's sweep into work.forces;
/// in.strain is set here. Advances the groups' law history.
void sweep_bonds(const Lattice& lattice, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work);

/// sweep_bonds, then force[3p..] = the bonded force on every particle (overwritten).
void bonded_forces(const Lattice& lattice, ShearForm form, const std::vector<BondGroup*>& groups,
                   const BondSweepInput& in, BondedWork& work, double* force);

} // namespace sb::lattice
