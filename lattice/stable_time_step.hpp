// A rigorous bound on the highest frequency of the lattice and the central-difference time step
// from it: omega_max^2 <= max_r sum_c |K_rc| / m_r (Gershgorin over the rows of M^-1 K, which
// holds for the non-symmetric `paper` stiffness too), and dt = safety x 2 / omega_max.
//
// Row sums, three per particle, N/m:
//  - normal springs: 2 t k_n |n_a| |n|_1 per bond end (t = the law's largest tangent factor);
//  - shear springs: s_b = S_b u with S_b the 3 x 3N map through the least-squares strains of both
//    ends (blocks (l/2) P M_pk, M_pk = 1/2 [(g_pk . n) I + g_pk (x) n], P = I - n n). Conservative:
//    K_s = sum_b k_s S_b^T S_b, |K_s| <= sum_b |k_s| |S_b|^T |S_b|; paper: rows of i and j get
//    |k_s| |S_b| 1;
//  - contact: SurfaceContact::stiffness_bound() on top.
// With bond dashpots (c_b n n^T blocks of the damping matrix C) the same rows of M^-1 C bound the
// damping rate gamma_max, and the step of the explicit scheme with a damping force on the
// half-step velocity, stable to omega dt <= 2 / (zeta + sqrt(1 + zeta^2)) for each mode, is
// dt = safety x 2 / (gamma_max / 2 + sqrt(gamma_max^2 / 4 + omega_max^2)) (damped_time_step).
#pragma once

#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"

#include <vector>

namespace sb::lattice {

/// Gershgorin row sums of the bonded stiffness, 3 rows per particle. `tangent_factor[body]` bounds
/// the tangent stiffness of that body's normal springs relative to k_n (1 for every law here).
/// The result does not depend on `threads`.
std::vector<double> bonded_stiffness_bound(const Lattice& lattice, ShearForm form,
                                           const std::vector<double>& tangent_factor,
                                           int threads = 1);

struct TimeStepBound {
  double omega_max = 0;   // rad/s (upper bound)
  double dt_critical = 0; // 2 / omega_max, s
  int critical_particle = -1;
};

/// max over rows of bonded[r] / m_p, 3 rows per particle.
TimeStepBound time_step_bound(const std::vector<double>& bonded, const std::vector<double>& mass);
/// max over rows of (bonded[r] + extra rows) / m_p with extra on some particles only: particle p's
/// rows are extra[3 extra_index[p] ..] (none where extra_index[p] < 0 or the index is empty), as
/// SurfaceContact keeps them.
TimeStepBound time_step_bound(const std::vector<double>& bonded, const std::vector<double>& extra,
                              const std::vector<int>& extra_index, const std::vector<double>& mass);

/// The largest row / mass ratio, 1/s^2, and its particle (-1: no positive row).
struct RowRatio {
  double value = 0;
  int particle = -1;
};
/// max over the particles' extra rows (indexed as above; none where `extra` is empty) of
/// extra_r / m_p: what those rows add to omega^2 at most (lattice_frequency.hpp).
RowRatio largest_extra_row_ratio(const std::vector<double>& extra,
                                 const std::vector<int>& extra_index,
                                 const std::vector<double>& mass);

/// gamma_max, 1/s: the largest Gershgorin row sum of M^-1 C for bond dashpots c (N s/m, one per
/// bond): 2 c_b |n_a| |n|_1 per bond end, as the normal springs' rows. 0 without dashpots.
double damping_rate_bound(const Lattice& lattice, const std::vector<double>& dashpot);

/// The undamped critical step 2 / omega_max shortened for a damping rate gamma_max:
/// 2 / (gamma_max / 2 + sqrt(gamma_max^2 / 4 + omega_max^2)).
double damped_time_step(const TimeStepBound& bound, double gamma_max);

} // namespace sb::lattice
