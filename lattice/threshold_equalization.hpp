// lattice.thresholds = "equalized": every bond's normal thresholds at the deformation the bond
// itself has when the body carries the card's threshold strain.
//
// Under a homogeneous strain every spring of the continuum's bundle has the affine strain of its
// direction; the bonds of a random lattice in equilibrium spread around it (the ratio r = bond
// strain / affine strain has sd ~0.34 under hydrostatic strain whatever the size,
// bench/lattice_bond_strain_spread), so with one threshold for every bond a quarter of them
// yield at 0.8 of the card's strain and the lattice's yield comes early and gradual. This
// correction measures r per bond once, in the relaxed elastic state of a hydrostatic strain
// (particles on a free surface or bonded to another body held at the affine field, the rest in
// equilibrium by conjugate gradients, with the run's shear springs), and multiplies the bond's
// normal thresholds (u_c1, u_c2, u_n* and the rate law's v_ref, on top of the strain mode's
// l / l_ref) by it: along that path every bond then reaches its threshold at the same applied
// strain, the card's. Hydrostatic is the path that loads every direction alike (any other would
// leave bonds across it unmeasured); along others the bonds keep part of their spread (the
// material driver measures how much). The shear threshold u_s* stays the strain mode's (the shear
// deformations come from the local strains, a different field). A ratio outside
// [kMinFactor, kMaxFactor] (a bond that barely strains, or shortens, under the hydrostatic
// stretch) says nothing about when the bond yields: such a bond keeps factor 1, so that none
// breaks at a small fraction of the card's deformation along a path unlike the measured one.
// Measured on the dense lattice, before porosity removes particles: the concentration around a
// pore is the porous material's, not the lattice's to remove (the factors follow the bonds that
// remain).
#pragma once

#include "lattice/lattice.hpp"
#include "workbench/input/lattice_settings.hpp"

#include <cstddef>

namespace sb::lattice {

struct EqualizationReport {
  int iterations = 0;      // conjugate-gradient iterations of the relaxation
  double mean = 1, sd = 0; // of the bonds' ratios r
  double min = 1, max = 1;
  std::size_t unequalized = 0; // bonds whose ratio was outside the bounds (factor 1)
  std::size_t bonds = 0;       // bonds measured (all of the dense lattice)
  double seconds = 0;          // wall time of the measurement
};

constexpr double kMinFactor = 0.25, kMaxFactor = 4.0;

/// Fills lattice.bonds.threshold_factor (one per bond) as above, relaxing with the shear springs
/// of `form` (`paper`'s stiffness is not symmetric, so conjugate gradients take `conservative`'s
/// in its place). Throws RunError when the relaxation does not converge.
EqualizationReport equalize_thresholds(Lattice& lattice, ShearForm form, int threads);

} // namespace sb::lattice
