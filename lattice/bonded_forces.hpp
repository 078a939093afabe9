// The bonded part of the lattice force, one pipeline for the time loop (Solver), the linear
// operator (ElasticOperator), the material block and the elasticity measurement:
//   local strains (with shear springs; F and H zeroed in the same pass)
//   -> every group's bonds in one pass each: law, f_n, f_s, and their sums into F and H
//      (thread_partition.hpp: each thread its own particles' bonds, then the cross bonds)
//   -> conservative multi-body shear from H.
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"
#include "lattice/thread_partition.hpp"

#include <vector>

namespace sb::lattice {

/// Work arrays of the pipeline, sized for a lattice and a shear form.
struct BondedWork {
  std::vector<double> strain;  // 6 per particle (shear springs only)
  std::vector<double> hstress; // 6 per particle (conservative shear only)
  std::vector<double> force;   // 3 per particle: sweep_bonds' particle sums (not kept by it)
  BondForces forces;           // f_n, f_s of the recorded bonds (every bond unless told)
  ThreadPartition partition;   // made for the threads of the last call
  BondedWork() = default;
  BondedWork(const Lattice& lattice, ShearForm form);
};

/// sweep_bonds without the multi-body shear: local strains at in.u (with shear springs), then
/// every group's sweep into work.forces, the particle sums into `force` (3 per particle,
/// overwritten) and work.hstress; in.strain is set here. Advances the groups' law history.
void sweep_bonds(const Lattice& lattice, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work, double* force);
/// The same into work.force (for a caller that wants the per-bond forces only).
void sweep_bonds(const Lattice& lattice, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work);

/// sweep_bonds, then force[3p..] = the bonded force on every particle (overwritten).
void bonded_forces(const Lattice& lattice, ShearForm form, const std::vector<BondGroup*>& groups,
                   const BondSweepInput& in, BondedWork& work, double* force);

} // namespace sb::lattice
