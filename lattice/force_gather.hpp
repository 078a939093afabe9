// Kernels of particle forces besides the bond sweep's own sums (bond_group.hpp): the fused pass of
// a lattice of linear normal springs, and the conservative multi-body shear force from H (a
// gather over each particle's CSR row: no write conflicts, deterministic for any thread count).
//
// Two shear forms (lattice.shear; `none` keeps normal springs only):
//  - `paper`: the seed's reading of Eq. 4, the shear force f_s = k_s s of each bond applied as
//    an equal and opposite pair, +f_s on i and -f_s on j. It is not the gradient of the shear
//    energy (s depends on the neighbours' displacements through the least-squares strains), so
//    its stiffness is not symmetric and an undamped run can gain energy.
//  - `conservative`: the exact gradient of W = sum_b 1/2 k_s |s_b|^2 (DESIGN.md, "The
//    energy-consistent multi-body shear force"): H_p = 1/2 sum_{b at p} T_b with
//    T_b = l sym(f_s (x) n); then F_p += sum_k (H_p g_pk - H_k g_kp), which in scatter form is
//    "F_k -= H_p g_pk for every neighbour k of p, F_p += sum_k H_p g_pk".
#pragma once

#include "lattice/bond_group.hpp"
#include "lattice/lattice.hpp"
#include "workbench/input/lattice_settings.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

/// The Poisson ratio of an isotropic lattice of normal springs only (k_s = 0 in Eq. 5-6).
constexpr double kNormalSpringPoissonRatio = 0.25;

/// "conservative" | "paper" | "none" (the case's lattice.shear).
inline const char* shear_form_name(ShearForm form) {
  return enum_name(form);
}

/// force[3p..] = sum over p's bonds of k_n ((u_k - u_p).n) n: the whole force of a lattice of
/// linear normal springs (every law linear, shear form none) in one pass over the bonds, no
/// per-bond results kept. Overwrites force; `scratch` holds the other threads' partial forces
/// (the sum depends on the thread count at round-off level, never on the schedule).
void linear_normal_spring_forces(const Lattice& lattice, const double* u, double* force,
                                 std::vector<double>& scratch, int threads);

/// Adds the conservative multi-body shear forces from H (see above) to force.
void add_multibody_shear_forces(const Lattice& lattice, const double* hstress, double* force,
                                int threads);

} // namespace sb::lattice
