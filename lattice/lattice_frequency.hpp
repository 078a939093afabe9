// The lattice's highest natural frequency measured rather than bounded, for lattice.time_step =
// "measured": dt = safety x 2 / omega with omega from Lanczos on the bonded stiffness (the
// recurrence: workbench/base/lanczos.hpp) instead of the Gershgorin row sums, which on these
// lattices lie 1.5-1.8 x above the true omega_max (1.72-1.80 on the headline's; README).
//
// Contact adds rows during a run. For its stiffness K_c (penalty springs k c c^T (x) n n^T), as
// for any symmetric matrix, K_c <= D_c, the diagonal of its absolute row sums (D_c - K_c is
// diagonally dominant with a non-negative diagonal), and by Weyl's inequality
//   omega^2 <= omega_K^2 + max_r D_c,r / m_r,
// a bound that needs no new eigenvalue when the contact candidates change. SurfaceContact's
// rows are an envelope of those sums over a rebuild interval (every candidate face a slave
// may touch before the next rebuild), so the bound holds until then.
#pragma once

#include "lattice/lattice.hpp"
#include "lattice/stable_time_step.hpp"
#include "workbench/input/lattice_settings.hpp"

#include <vector>

namespace sb::lattice {

/// Lanczos steps of the measured omega: 30 give omega of the headline's lattices within 4.5e-4
/// of 120 steps (bench/lattice_time_step), of the test cube within 1.1e-3 of its exact value;
/// it approaches from below, and the step's safety (at most kLanczosMargin) keeps the margin.
constexpr unsigned int kLanczosSteps = 30;

/// omega_max (rad/s) of the lattice's springs, every one elastic with k_n times its body's
/// `tangent_factor` (the laws' largest tangent, as the Gershgorin rows take it), under `form`
/// (conservative or none: a symmetric stiffness; `paper` is not and throws std::logic_error).
/// Rollers are left out: constraining a system does not raise its top frequency. With a factor
/// other than 1 the lattice's k_n are scaled for the measurement and restored bit for bit after
/// it (a copy of k_n, not of the lattice).
double measured_omega_max(Lattice& lattice, ShearForm form,
                          const std::vector<double>& tangent_factor, int threads,
                          unsigned int steps = kLanczosSteps);

/// The bound on omega for the measured bonded omega plus the contact rows `extra` (N/m, particle
/// p's at 3 extra_index[p], as SurfaceContact keeps them; none where the index is < 0 or `extra`
/// is empty): omega^2 = omega_bonded^2 + max_r extra_r / m_p. critical_particle is the row's
/// particle when contact raises it, else -1.
TimeStepBound measured_time_step_bound(double omega_bonded, const std::vector<double>& extra,
                                       const std::vector<int>& extra_index,
                                       const std::vector<double>& mass);

} // namespace sb::lattice
