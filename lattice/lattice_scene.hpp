// From a Scene to everything the lattice solver needs: the tet mesh of the scene's geometry at
// the lattice particle size, the lattice with each body's card, porosity, laws and their
// parameters, rollers, gauges and the initial velocity field.
#pragma once

#include "lattice/bond_gauge.hpp"
#include "lattice/fabric_correction.hpp"
#include "lattice/lattice.hpp"
#include "lattice/lattice_build.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/law_parameters.hpp"
#include "lattice/porosity.hpp"
#include "lattice/rollers.hpp"
#include "lattice/threshold_equalization.hpp"
#include "workbench/input/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sb::lattice {

struct SceneModel {
  Lattice lattice;
  BuildReport build;
  PorosityReport porosity;
  std::optional<EqualizationReport> equalization; // lattice.thresholds = "equalized"
  std::vector<FabricCorrection> fabric;           // lattice.fabric = "axial", per lattice body
  std::vector<std::string> porous_bodies;         // bodies porosity removed particles from
  std::vector<int> scene_body;                    // lattice body index -> scene.bodies index
  std::vector<std::string> laws;                  // per lattice body
  std::vector<LawParameters> parameters;          // per lattice body
  RollerConstraints rollers;
  std::vector<GaugeDefinition> gauges;
  double gauge_slab = 0; // m (bond_gauge.hpp)
  GaugeKind gauge_kind = GaugeKind::slab;
  GaugeForce gauge_force = GaugeForce::spring;
  std::vector<double> relaxation_kappa; // per lattice body: kappa_M ("relaxed" alpha; else 1)
  std::vector<std::pair<double, double>> spring_factors; // per lattice body: k_n, k_s factors
                                                         // ("matched" alpha; else 1, 1)
  std::vector<double> initial_velocity;                  // 3 per particle
  SolverSettings settings;
};

/// Builds the model. Throws InputError for a body of the mesh the scene does not define (or the
/// reverse), an unknown law or setting, or a gauge that cuts no bond. `z_max`: the lattice of a
/// coupled run, only the mesh's cells below that plane (mesh_region.hpp: cells_below); the scene's
/// bodies without a cell there are left out.
SceneModel build_scene_model(const Scene& scene, const std::filesystem::path& cache_dir,
                             int threads, std::optional<double> z_max = std::nullopt);

} // namespace sb::lattice
