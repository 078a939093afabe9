#include "continuum/omega_max.hpp"

#include <deal.II/lac/tridiagonal_matrix.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sb::continuum {

namespace {

// (x, y)_M = sum_i x_i m_i y_i over this rank's entries, summed over the ranks.
double mass_dot(const DistributedVector& x, const DistributedVector& mass,
                const DistributedVector& y, DistributedVector& scratch) {
  scratch = x;
  scratch.scale(mass);
  return scratch * y;
}

} // namespace

double lanczos_lambda_max(
    const std::function<void(const DistributedVector&, DistributedVector&)>& stiffness,
    const DistributedVector& mass, const DistributedVector& inv_mass,
    const DistributedVector& start, unsigned int steps) {
  DistributedVector q(start), q_prev(start), w(start), scratch(start);
  q_prev = 0;
  const double norm0 = std::sqrt(mass_dot(q, mass, q, scratch));
  if (!(norm0 > 0)) return 0;
  q /= norm0;
  std::vector<double> alpha, beta;
  for (unsigned int j = 0; j < steps; ++j) {
    stiffness(q, w);         // w = K q
    alpha.push_back(q * w);  // (q, M^-1 K q)_M = q.K q
    w.scale(inv_mass);       // w = M^-1 K q
    w.add(-alpha.back(), q); // three-term recurrence
    if (j > 0) w.add(-beta.back(), q_prev);
    const double b = std::sqrt(std::max(mass_dot(w, mass, w, scratch), 0.0));
    if (j + 1 == steps || !(b > 1e-12 * std::abs(alpha.back()))) break; // invariant subspace
    beta.push_back(b);
    q_prev = q;
    q = w;
    q /= b;
  }
  const unsigned int m = static_cast<unsigned int>(alpha.size());
  dealii::TridiagonalMatrix<double> t(m, true);
  for (unsigned int i = 0; i < m; ++i) {
    t(i, i) = alpha[i];
    if (i + 1 < m) t(i, i + 1) = beta[i];
  }
  t.compute_eigenvalues();
  double lambda = 0;
  for (unsigned int i = 0; i < m; ++i)
    lambda = std::max(lambda, t.eigenvalue(i));
  return lambda;
}

} // namespace sb::continuum
