// Porosity (seed Sec. 3.4): a fraction of the particles of the porous bodies is removed at
// random (seeded, reproducible on every platform: a 64-bit Mersenne twister drives a
// Fisher-Yates selection), with their bonds. What is left may hold mechanisms, which the paper's
// 0.2 and 0.3 porosity make common (they stopped the headline as "instabilities" that a smaller
// time step did not cure, the same particle at the same time): a particle held by fewer than
// kMinBonds bonds, or by bonds that do not span 3D (a flat or linear star), has a direction with
// no stiffness, and a cluster cut off from its body by the pores floats free. Both are removed,
// repeatedly until none is left: particles first, then every part of a bonded body but its
// largest. The porosity achieved is everything removed over the particles of the porous bodies
// before removal (the seed's definition: excavated particles over the original model's).
#pragma once

#include "lattice/lattice.hpp"

#include <vector>

namespace sb::lattice {

struct PorosityReport {
  double requested = 0;
  double achieved = 0;
  std::size_t eligible = 0;   // particles of the porous bodies before removal
  std::size_t removed = 0;    // drawn at random
  std::size_t mechanisms = 0; // too few bonds, or bonds not spanning 3D
  std::size_t indefinite = 0; // dominating a patch whose stiffness is indefinite
  std::size_t detached = 0;   // in clusters cut off from their body
  std::size_t clusters = 0;   // how many such clusters
};

/// A particle needs this many bonds ...
constexpr int kMinBonds = 4;
/// ... whose directions span 3D: the smallest eigenvalue of the mean n n^T (1/3 for an isotropic
/// star, 0 for a flat one) at least this.
constexpr double kMinBondSpan = 0.05;

/// A patch (local_stiffness.hpp) cannot hold its particles when its smallest eigenvalue is below
/// this x its largest diagonal entry. Negative eigenvalues grow whatever the time step (measured
/// runaways: -3e-4 ... -1e-2 of it); a 1-ring patch that is barely positive can still be the
/// centre of a mode that reaches beyond it (measured: a PMMA rim particle with 5 bonds, 1-ring
/// lambda_min 0.0043 x lambda_max, its speed growing by 0.8 /us), so the margin is positive.
constexpr double kPatchMargin = 0.01;

/// Patches are looked at around particles with at most this many kept bonds (a full lattice has
/// ~13 per particle; the measured runaways had 4, 6 and 8).
constexpr int kThinnedBonds = 9;

/// porous_body[b] != 0 marks the bodies that get pores; `threads` look at the patches. Throws
/// InputError unless 0 <= porosity < 1.
PorosityReport remove_random_particles(Lattice& lattice, double porosity, long seed,
                                       const std::vector<unsigned char>& porous_body,
                                       int threads = 1);

} // namespace sb::lattice
