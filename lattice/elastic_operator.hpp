// The elastic force of a lattice as a linear operator f = -K u, through the time loop's own
// pipeline (bonded_forces.hpp) with every spring elastic.
// Used to check the stiffness (symmetry, definiteness), for static relaxation and power
// iteration, and by the benchmarks.
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/bonded_forces.hpp"
#include "lattice/lattice.hpp"
#include "lattice/law_elastic.hpp"

#include <vector>

namespace sb::lattice {

class ElasticOperator {
public:
  ElasticOperator(const Lattice& lattice, ShearForm form, int threads = 1);
  /// f = -K u (3 per particle each).
  void apply(const double* u, double* f);
  std::size_t size() const { return 3 * L_.particle_count(); }

private:
  const Lattice& L_;
  ShearForm form_;
  int threads_;
  BondedWork work_;
  LawBondGroup<ElasticLaw> springs_; // every bond, elastic
};

} // namespace sb::lattice
