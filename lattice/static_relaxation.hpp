// Static equilibrium of an elastic lattice with some particles held: minimises the elastic
// energy over the free particles by conjugate gradients on K (applied through ElasticOperator,
// conservative shear form, whose K is symmetric).
#pragma once

#include "lattice/elastic_operator.hpp"

#include <vector>

namespace sb::lattice {

struct RelaxationResult {
  int iterations = 0;
  double residual = 0; // |r| / |r0|
  double energy = 0;   // elastic energy of the relaxed state, J
  bool converged = false;
};

/// u (3 per particle) holds the prescribed displacements of the held particles (held[p] != 0)
/// and the initial guess of the others; on return the free particles are in equilibrium.
RelaxationResult relax_free_particles(ElasticOperator& K, const std::vector<unsigned char>& held,
                                      std::vector<double>& u, double tolerance = 1e-8,
                                      int max_iterations = 5000);

/// Elastic energy 1/2 u.K u = -1/2 u.f(u).
double elastic_energy(ElasticOperator& K, const std::vector<double>& u);

} // namespace sb::lattice
