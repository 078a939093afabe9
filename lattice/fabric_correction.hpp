// lattice.fabric = "axial". Eq. 5-6 assume bonds in every direction alike, but a lattice of gmsh
// tets of a thin plate is stiffer across the plate than in its plane: the headline's 6 mm marble
// plate measures, in its interior, M along x / y / z -3.7 / -3.6 / +8.3 % against the card with
// the isotropic E within 0.3 % (README "The lattice is not isotropic"), and a plate-impact wave
// runs along z. This correction multiplies every spring of a body, k_n and k_s alike, by
//   g(n) = c (1 + a P2(n_z)),   P2(x) = (3 x^2 - 1) / 2,
// a chosen so that the body's affine uniaxial-strain modulus along z equals the mean of those along
// x and y, c so that the mean of the three stays as built (so the alpha calibrations, which set
// that level, keep their meaning). For a uniaxial strain e along axis k the affine bond
// deformations are delta = l e n_k^2 and s = l e (n_k e_k - n_k^2 n), and the bond-virial modulus
// of a region is
//   M_k = (1 / V) sum_b w_b l^2 g_b [k_n n_k^4 + k_s (n_k^2 - n_k^4)],
// w_b the bond's share in the region (half per end inside it, as the virial of its particles
// counts it; elasticity_measure.hpp); linear in g, so a and c follow in closed form. The region is
// the body's interior particles (interior_particles: the surface layer has its own fabric, and a
// correction fitted to the whole plate overshoots its interior: measured -6 % along z); a body
// with fewer than kFabricMinInteriorParticles of them (the headline's 2 mm marble1) is fitted over
// all its bonds. Only z is corrected: the plane's two axes stay as built (the headline's marble2
// and PMMA: 0.1-0.8 points apart; its flyer 1.7).
#pragma once

#include "lattice/lattice.hpp"

#include <string>
#include <vector>

namespace sb::lattice {

/// Fewer interior particles than this and a body is fitted on all its bonds: it is then a layer
/// or two thick (the headline's 2 mm marble1 has none), and a handful of particles would stand
/// for it (the patch test's 12 d cube has 420).
constexpr std::size_t kFabricMinInteriorParticles = 100;
/// The largest |a| applied: beyond it a spring along z keeps half its stiffness or less (a < 0) or
/// gains half or more (a > 0), no longer a small correction of the fabric.
constexpr double kFabricMaxA = 0.5;

struct FabricCorrection {
  std::string body;
  bool interior = true;           // fitted on the interior particles (else on every bond)
  bool refused = false;           // |a_fit| >= kFabricMaxA, or no bonds: left as built
  double a_fit = 0;               // the a the fit asked for (applied unless refused)
  double a = 0, c = 1;            // g(n) = c (1 + a P2(n_z)) as applied
  double M_before[3] = {1, 1, 1}; // affine M along x, y, z over their mean, as built
  double M_after[3] = {1, 1, 1};  // the same after the correction, over the mean as built
};

/// Corrects every body of L (its bonds: Bonds::body) and returns what it did, per body. A body
/// whose fit needs |a| >= kFabricMaxA, or that has no bonds, is left as built (refused).
std::vector<FabricCorrection> correct_axial_fabric(Lattice& L);

} // namespace sb::lattice
