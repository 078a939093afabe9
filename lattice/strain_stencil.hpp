// Setup of the least-squares local strain (see StrainStencil in lattice.hpp).
#pragma once

#include "lattice/lattice.hpp"

#include <Eigen/Core>

namespace sb::lattice {

/// g_pk = A_p^+ d_pk for every adjacency entry. Eigen directions of A_p with
/// lambda < rank_tolerance * lambda_max are dropped (pseudo-inverse); such particles are listed
/// in rank_deficient.
/// A_p^+ (the pseudo-inverse of A_p = sum_k d_pk (x) d_pk over the eigen directions above
/// rank_tolerance x lambda_max); `rank` the directions kept, `eigen_ratio` lambda_min / lambda_max.
Eigen::Matrix3d stencil_inverse(const Eigen::Matrix3d& A, double rank_tolerance, int& rank,
                                double& eigen_ratio);

/// A_p = sum_k d_pk (x) d_pk over p's bonded neighbours, d_pk = X_k - X_p (X: 3 per particle).
Eigen::Matrix3d stencil_matrix(const double* X, const Adjacency& adjacency, std::size_t p);

/// The entry (k -> p) of p's entry q = (p -> k) (found in k's row, which is sorted by neighbour).
int reverse_entry(const Adjacency& adjacency, std::size_t p, int q);

/// The default rank tolerance of build_strain_stencil.
constexpr double kStencilRankTolerance = 1e-6;

/// The particles' stencils on `threads` (each particle's own; the same stencil for any count).
StrainStencil build_strain_stencil(const Particles& particles, const Adjacency& adjacency,
                                   double rank_tolerance = kStencilRankTolerance, int threads = 1);

} // namespace sb::lattice
