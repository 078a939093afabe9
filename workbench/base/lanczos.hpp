// The highest natural frequency of a lumped-mass system, omega_max^2 = lambda_max(M^-1 K), by
// Lanczos in the mass inner product, for both methods' explicit steps (dt < 2 / omega_max).
//
// M^-1 K is self-adjoint in (x, y)_M = x.My, so m steps of the three-term recurrence build an m x m
// tridiagonal T whose largest eigenvalue approaches lambda_max from below much faster than the
// power iteration's Rayleigh quotient does (Kaniel-Paige): 15-30 steps, where the power iteration
// needs hundreds on a lattice whose top modes lie close together. The estimate never exceeds the
// true value (it is a Rayleigh quotient over the Krylov space), so a caller keeps a margin (a
// safety factor on the step).
//
// The recurrence is written once here, on the caller's vectors through a small policy (deal.II's
// distributed vectors in the continuum, std::vector in the lattice):
//   struct Ops {
//     void stiffness(const V& x, V& y);           // y = K x
//     double mass_dot(const V& x, const V& y);    // (x, y)_M, summed over every rank
//     double dot(const V& x, const V& y);         // x.y, summed over every rank
//     void scale_by_inverse_mass(V& x);           // x = M^-1 x
//     void add(V& y, double a, const V& x);       // y += a x
//     void scale(V& x, double a);                 // x *= a
//   };
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sb {

/// The largest fraction of 2 / omega a step may take where omega is a Lanczos estimate (which
/// approaches omega_max from below): what the estimate may still miss, with 30 steps 1e-3 at
/// most where measured (tests, bench/lattice_time_step), stays well inside the other 5 %.
constexpr double kLanczosMargin = 0.95;

/// Largest eigenvalue of the symmetric tridiagonal matrix with diagonal `a` and off-diagonal `b`
/// (b.size() == a.size() - 1), by bisection on the Sturm sequence count inside the Gershgorin
/// interval: to a relative 1e-15, with no library.
inline double tridiagonal_lambda_max(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t m = a.size();
  if (m == 0) return 0;
  double lo = a[0], hi = a[0];
  for (std::size_t i = 0; i < m; ++i) {
    const double r = (i > 0 ? std::abs(b[i - 1]) : 0.0) + (i + 1 < m ? std::abs(b[i]) : 0.0);
    lo = std::min(lo, a[i] - r);
    hi = std::max(hi, a[i] + r);
  }
  // Number of eigenvalues below x: the negative pivots of the LDL^T of T - x I.
  const auto below = [&](double x) {
    std::size_t count = 0;
    double d = 1;
    for (std::size_t i = 0; i < m; ++i) {
      d = a[i] - x - (i > 0 ? b[i - 1] * b[i - 1] / d : 0.0);
      if (d == 0) d = -1e-300 * (std::abs(x) + 1); // a zero pivot counts as negative
      if (d < 0) ++count;
    }
    return count;
  };
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(std::abs(lo), std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (below(mid) == m)
      hi = mid; // every eigenvalue is below mid
    else
      lo = mid;
  }
  return hi;
}

/// lambda_max(M^-1 K) from `steps` Lanczos steps started at `q` (any vector with a component along
/// the top mode: a pseudo-random one). Never above the true value but for round-off.
template <class V, class Ops> double lanczos_lambda_max(Ops& ops, V q, unsigned int steps) {
  if (steps == 0) return 0;
  V q_prev(q), w(q);
  ops.scale(q_prev, 0.0);
  const double norm0 = std::sqrt(ops.mass_dot(q, q));
  if (!(norm0 > 0)) return 0;
  ops.scale(q, 1.0 / norm0);
  std::vector<double> alpha, beta;
  for (unsigned int j = 0; j < steps; ++j) {
    ops.stiffness(q, w);            // w = K q
    alpha.push_back(ops.dot(q, w)); // (q, M^-1 K q)_M = q.K q
    ops.scale_by_inverse_mass(w);   // w = M^-1 K q
    ops.add(w, -alpha.back(), q);   // the three-term recurrence
    if (j > 0) ops.add(w, -beta.back(), q_prev);
    const double b = std::sqrt(std::max(ops.mass_dot(w, w), 0.0));
    if (j + 1 == steps || !(b > 1e-12 * std::abs(alpha.back()))) break; // invariant subspace
    beta.push_back(b);
    std::swap(q_prev, q);
    q = w;
    ops.scale(q, 1.0 / b);
  }
  beta.resize(alpha.size() - 1);
  return tridiagonal_lambda_max(alpha, beta);
}

} // namespace sb
