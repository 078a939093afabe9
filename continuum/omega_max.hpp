// The highest natural frequency of the lumped-mass system, omega_max^2 = lambda_max(M^-1 K), for
// the stability check of the explicit step (dt < 2 / omega_max).
//
// Lanczos in the mass inner product (the recurrence: workbench/base/lanczos.hpp): m steps build
// an m x m tridiagonal T whose largest eigenvalue approaches lambda_max from below much faster
// than the power iteration's Rayleigh quotient (Kaniel-Paige). On the headline mesh 15 steps give
// 2/omega_max = 123.6 ns where 30 power steps gave 125.3 ns (both approach it from above).
#pragma once

#include <deal.II/lac/la_parallel_vector.h>

#include <functional>

namespace sb::continuum {

using DistributedVector = dealii::LinearAlgebra::distributed::Vector<double>;

/// lambda_max(M^-1 K) estimated from `steps` Lanczos steps (M diagonal: `mass`, its inverse
/// `inv_mass`, as the time loop holds them). `stiffness(x, y)` sets y = K x for
/// x in the constrained space (rollers) and returns y projected on it too; `start` is any
/// vector with a component along the top mode (a pseudo-random one). Never above the true value.
double lanczos_lambda_max(
    const std::function<void(const DistributedVector&, DistributedVector&)>& stiffness,
    const DistributedVector& mass, const DistributedVector& inv_mass,
    const DistributedVector& start, unsigned int steps = 15);

} // namespace sb::continuum
