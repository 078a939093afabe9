// The lattice half of the material-point driver: a cube of one body's lattice (side 10 d by
// default, the
// same mesher, particle size, realization, alpha mode and spring calibration as the scene's
// lattice) driven along a homogeneous strain path (workbench/run/material_path.hpp).
//
// Boundary: every surface particle follows the affine field u = e G0 X. Interior: the particles
// are in static equilibrium at every point of the path, the lattice's own non-affine relaxation
// included (without it a random lattice is about 9 % stiffer in uniaxial strain than the card,
// lattice/relaxed_calibration.hpp). Each increment starts from the elastic relaxed field of the
// path (one conjugate-gradient solve for the unit gradient, scaled by e) plus the correction the
// inelastic springs needed at the previous increment, and is relaxed by damped (heavy-ball)
// iterations of the time loop's own bonded force, with the body's law advancing its history at
// every iteration, until the interior's residual force is below 1e-4 of a bond force of the
// increment. The stress is the block's mean stress from the boundary's reactions,
//   sigma = (1/V) sum over surface particles of sym(f_ext (x) X),
// which in equilibrium is the volume average of the stress of the whole block (virial theorem;
// for an elastic block it is the energy's 2U / (V e^2), whatever the relaxation), so it is the
// homogenised stress of the interior without the nodal-volume bias of a per-particle bond virial
// (+3 % on M_zz of a 10 d cube). Damage is the mean bond damage of the interior particles (those
// with no surface neighbour). Rate laws see the path's time.
#pragma once

#include "lattice/force_gather.hpp"
#include "lattice/lattice.hpp"
#include "lattice/law_parameters.hpp"
#include "lattice/threshold_equalization.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/material_path.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sb::lattice {

struct MaterialBlock {
  Lattice lattice;
  std::string law;
  LawParameters parameters;
  ShearForm shear_form = ShearForm::conservative;
  std::vector<int> interior; // particles whose stress is reported
  double relaxation_kappa = 1.0;
  long realization = 1;
  std::optional<EqualizationReport> equalization; // lattice.thresholds = "equalized"
};

/// The block of `body` for `scene`'s lattice settings (lattice.realization replaced by
/// `realization`), a cube of side `cells` x d (calibrated as the scene is: `relaxed` on the
/// kRelaxCubeCells cube, `matched` on the kMatchCubeCells cube of that realization, whatever the
/// block's side). Throws InputError for an unknown law or a missing law parameter.
MaterialBlock build_material_block(const Scene& scene, const Body& body,
                                   const std::filesystem::path& cache_dir, long realization,
                                   double cells, int threads);

/// Mean stress of a block in equilibrium from the forces `force` (the bonded force on every
/// particle) at the held particles (header comment).
StressVoigt reaction_stress(const Lattice& lattice, const std::vector<unsigned char>& held,
                            const std::vector<double>& force);

struct BlockDriveReport {
  int total_iterations = 0;
  int max_iterations = 0;    // of one increment
  int unconverged = 0;       // increments that hit the iteration cap
  double worst_residual = 0; // of those, residual / tolerance
};

std::vector<MaterialSample> drive_material_block(MaterialBlock& block, StrainPathKind kind,
                                                 const StrainSchedule& schedule, int threads,
                                                 BlockDriveReport* report = nullptr);

} // namespace sb::lattice
