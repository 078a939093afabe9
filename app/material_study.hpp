// One body's laws along one strain path in both methods (the material-point driver): what
// `shockbench material` prints and `compare` puts in its report for each inelastic body.
#pragma once

#include "lattice/relaxed_calibration.hpp"
#include "workbench/input/scene.hpp"
#include "workbench/run/material_path.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb::cli {

struct MaterialCurve {
  std::string method; // "lattice" | "continuum"
  std::string law;
  long realization = 0; // the lattice block's realization (0 for the continuum)
  std::vector<MaterialSample> samples;
  double wall_s = 0;
};

struct MaterialStudy {
  StrainPathKind kind = StrainPathKind::uniaxial_strain;
  std::vector<MaterialCurve> curves;
  nlohmann::json figures; // material.json
  std::vector<std::string> warnings;
};

/// What one study drives: the path, its peak strain and rate, the increments per leg, the
/// lattice blocks (realizations lattice.realization, +1, ...) and their side in particle sizes.
struct MaterialDrive {
  StrainPathKind kind = StrainPathKind::uniaxial_strain;
  double peak_strain = 0.01;
  double rate = 1e4; // 1/s
  int steps_per_leg = 200;
  long realizations = 1;
  double block_cells = lattice::kRelaxCubeCells; // the relaxed calibration's cube
};

/// The continuum curve and one lattice curve per realization.
MaterialStudy run_material_study(const Scene& scene, const Body& body, const MaterialDrive& drive,
                                 int threads, const std::filesystem::path& cache_dir);

/// dir/material.csv, dir/material.json, dir/material.{png,svg}.
void write_material_study(const std::filesystem::path& dir, const Body& body,
                          const MaterialStudy& study);

/// The printed lines: each curve's peak and difference, the lattice ensemble.
std::string material_study_text(const MaterialStudy& study);

struct Options;
/// `compare`'s material points: each inelastic body (one per distinct card, set and laws) along
/// uniaxial strain to 1.5 x the strain of the elastic impact stress, at 1e5 /s, written to
/// o.out/material/<body>/; returns summary.json's "material".
nlohmann::json compare_material_points(const Scene& scene, const Options& o);

} // namespace sb::cli
