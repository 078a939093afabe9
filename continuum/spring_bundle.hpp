// The continuum image of a lattice of springs: a bundle of normal springs over the directions of
// the unit sphere plus the lattice's shear springs, under the same (affine) strain. With the
// lattice's springs smeared over directions (a microplane model), a spring along n sees the
// normal strain eps_n = n . eps . n and the shear strain eps n - eps_n n, and the stress is
//   sigma = A sum_k w_k f_k n_k (x) n_k  +  B (eps / 5 - tr(eps) I / 15)
// where f_k is the normal spring's force in strain units (f = eps_n while elastic) and the second
// term is the orientation average of the shear springs, sum_k w_k sym((eps n - eps_n n) (x) n)
// (exact for an isotropic set). Isotropic elasticity fixes A and B from the Lamé constants:
//   lambda = (A - B) / 15,  mu = A / 15 + B / 10   =>   A = 9 lambda + 6 mu,  B = 6 (mu - lambda)
// (B < 0 for nu > 1/4: the lattice's negative shear springs). Directions: the 21-point rule of
// Bazant & Oh (1986, degree 9) on the half sphere (n and -n are the same spring).
#pragma once

#include "continuum/law_common.hpp"
#include "workbench/physics/hugoniot_stiffening.hpp"

#include <array>

namespace sb::continuum {

constexpr int kBundleDirections = 21;

/// |v|^2 of a direction's shear strain.
inline double squared_norm(const std::array<double, 3>& v) {
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

struct SpringBundle {
  double A = 0, B = 0; // Pa

  static SpringBundle from(const Lame& l) {
    const auto c = sb::BundleConstants::from_lame(l.lambda, l.mu);
    return {c.A, c.B};
  }
  /// Unit directions and weights (summing to 1) of the rule.
  static const std::array<std::array<double, 3>, kBundleDirections>& directions();
  static const std::array<double, kBundleDirections>& weights();

  /// eps_n of every direction.
  static void normal_strains(const Sym2& eps, std::array<double, kBundleDirections>& out);

  /// A sum_k w_k f_k n_k (x) n_k.
  Sym2 normal_stress(const std::array<double, kBundleDirections>& f) const;
  /// Shear strain of every direction, s_k = eps n_k - eps_n n_k (e from normal_strains).
  static void shear_strains(const Sym2& eps, const std::array<double, kBundleDirections>& e,
                            std::array<std::array<double, 3>, kBundleDirections>& s);
  /// B sum_k w_k g_k sym(s_k (x) n_k): the shear springs with factors g_k (1 intact, 0 broken);
  /// with every g_k = 1 it is shear_stress(eps).
  Sym2 shear_stress(const std::array<std::array<double, 3>, kBundleDirections>& s,
                    const std::array<double, kBundleDirections>& g) const;
  /// The shear springs' stress B (eps / 5 - tr(eps) I / 15), and its energy density.
  Sym2 shear_stress(const Sym2& eps) const;
  double shear_energy(const Sym2& eps) const { return 0.5 * (shear_stress(eps) * eps); }
};

} // namespace sb::continuum
