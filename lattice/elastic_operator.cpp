#include "lattice/elastic_operator.hpp"

namespace sb::lattice {

ElasticOperator::ElasticOperator(const Lattice& L, ShearForm form, int threads)
    : L_(L), form_(form), threads_(threads), work_(L, form),
      springs_(0, L.bond_count(), LawParameters{}) {
  work_.forces.record(L.bond_count(), {}); // f = -K u is all it gives: no per-bond forces kept
}

void ElasticOperator::apply(const double* u, double* f) {
  BondSweepInput in;
  in.u = u;
  in.threads = threads_;
  bonded_forces(L_, form_, {&springs_}, in, work_, f);
}

} // namespace sb::lattice
