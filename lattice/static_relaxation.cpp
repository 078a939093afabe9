#include "lattice/static_relaxation.hpp"

#include <cmath>

namespace sb::lattice {

double elastic_energy(ElasticOperator& K, const std::vector<double>& u) {
  std::vector<double> f(u.size());
  K.apply(u.data(), f.data());
  double e = 0;
  for (std::size_t k = 0; k < u.size(); ++k)
    e -= 0.5 * u[k] * f[k];
  return e;
}

RelaxationResult relax_free_particles(ElasticOperator& K, const std::vector<unsigned char>& held,
                                      std::vector<double>& u, double tolerance,
                                      int max_iterations) {
  const std::size_t m = u.size();
  std::vector<double> r(m), p(m), Ap(m);
  const auto free = [&](std::size_t k) { return held[k / 3] == 0; };
  // Residual r = f(u) on the free dofs (f = -K u is the out-of-balance force).
  K.apply(u.data(), r.data());
  for (std::size_t k = 0; k < m; ++k)
    if (!free(k)) r[k] = 0;
  double rr = 0;
  for (double x : r)
    rr += x * x;
  const double rr0 = rr;
  p = r;
  RelaxationResult res;
  while (res.iterations < max_iterations && rr > tolerance * tolerance * rr0 && rr0 > 0) {
    K.apply(p.data(), Ap.data()); // -K p
    double pAp = 0;
    for (std::size_t k = 0; k < m; ++k) {
      Ap[k] = free(k) ? -Ap[k] : 0.0;
      pAp += p[k] * Ap[k];
    }
    if (!(pAp > 0)) break; // not positive definite on the free dofs
    const double a = rr / pAp;
    double rn = 0;
    for (std::size_t k = 0; k < m; ++k) {
      u[k] += a * p[k];
      r[k] -= a * Ap[k];
      rn += r[k] * r[k];
    }
    const double b = rn / rr;
    rr = rn;
    for (std::size_t k = 0; k < m; ++k)
      p[k] = r[k] + b * p[k];
    ++res.iterations;
  }
  res.residual = rr0 > 0 ? std::sqrt(rr / rr0) : 0.0;
  res.converged = res.residual <= tolerance;
  res.energy = elastic_energy(K, u);
  return res;
}

} // namespace sb::lattice
