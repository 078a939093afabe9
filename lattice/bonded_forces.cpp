#include "lattice/bonded_forces.hpp"

#include "lattice/strain_sweep.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace sb::lattice {

void BondForces::record(std::size_t bonds, const std::vector<int>& which) {
  for (int b : which) // (before anything changes: a refused list leaves the map as it was)
    if (b < 0 || static_cast<std::size_t>(b) >= bonds)
      throw std::logic_error(fmt::format("BondForces::record: bond {} of {}", b, bonds));
  every = false;
  recorded.clear();
  rows_before.clear();
  mapped = 0;
  int rows = 0;
  if (!which.empty()) {
    mapped = bonds;
    recorded.assign((bonds + 63) / 64, 0);
    for (int b : which)
      recorded[b / 64] |= std::uint64_t{1} << (b % 64);
    rows_before.resize(recorded.size());
    for (std::size_t w = 0; w < recorded.size(); ++w) {
      rows_before[w] = rows;
      rows += __builtin_popcountll(recorded[w]);
    }
  }
  packed.assign(4 * static_cast<std::size_t>(rows), 0.0);
}

std::size_t BondForces::row(std::size_t b) const {
  // (every bond: rows exist once a sweep laid them out; before that, none)
  const long r = b < (every ? packed.size() / 4 : mapped) ? row_map()(b) : -1;
  if (r < 0)
    throw std::logic_error(fmt::format("BondForces: the forces of bond {} are not recorded", b));
  return static_cast<std::size_t>(r);
}

BondedWork::BondedWork(const Lattice& L, ShearForm form) {
  const std::size_t n = L.particle_count();
  if (form != ShearForm::none) strain.assign(6 * n, 0.0);
  if (form == ShearForm::conservative) hstress.assign(6 * n, 0.0);
  // (the per-bond force rows are laid out by the first sweep, or by BondForces::record before)
}

void sweep_bonds(const Lattice& L, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work, double* force) {
  const int nt = std::max(1, in.threads);
  const std::size_t n = L.particle_count();
  if (work.partition.threads() != nt || work.partition.first.back() != static_cast<int>(n))
    work.partition = ThreadPartition::balanced(L.bonds, n, nt);
  if (!work.forces.sized_for(L.bond_count())) work.forces.resize(L.bond_count());
  in.bonds = &L.bonds;
  in.strain = nullptr;
  BondTargets out;
  out.bonds = &work.forces;
  out.force = force;
  out.form = form;
  if (form == ShearForm::conservative) out.hstress = work.hstress.data();
  if (form != ShearForm::none) {
    compute_local_strains(L.adjacency, L.stencil, in.u, work.strain.data(), force, out.hstress, n,
                          nt);
    in.strain = work.strain.data();
  } else {
    std::fill(force, force + 3 * n, 0.0);
  }
  for (BondGroup* g : groups)
    g->prepare(in, work.partition);
    // (A team smaller than asked for takes the missing threads' parts in turn: parts of different
    // threads never write the same particle.)
#pragma omp parallel num_threads(nt)
  for (int t = omp_thread(); t < nt; t += omp_team_size())
    for (BondGroup* g : groups)
      g->sweep_owned(in, out, t);
  for (BondGroup* g : groups) {
    g->sweep_cross(in, out);
    g->finish();
  }
}

void sweep_bonds(const Lattice& L, ShearForm form, const std::vector<BondGroup*>& groups,
                 BondSweepInput in, BondedWork& work) {
  work.force.resize(3 * L.particle_count());
  sweep_bonds(L, form, groups, in, work, work.force.data());
}

void bonded_forces(const Lattice& L, ShearForm form, const std::vector<BondGroup*>& groups,
                   const BondSweepInput& in, BondedWork& work, double* force) {
  sweep_bonds(L, form, groups, in, work, force);
  if (form == ShearForm::conservative)
    add_multibody_shear_forces(L, work.hstress.data(), force, in.threads);
}

} // namespace sb::lattice
