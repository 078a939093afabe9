// Case files (cases/**/*.toml) -> Scene. Every key is declared once in case_schema.cpp with its
// type, dimension, default and doc string; unknown keys are errors that suggest the nearest key.
#pragma once

#include "workbench/input/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sb {

/// Reads a case, its material cards and the gauge planes of its geometry (which needs a mesh:
/// the coarsest one the case asks for, from the cache). `overrides` are "key=value" strings as
/// given to --set. Throws InputError with one line on any bad input.
Scene load_scene(const std::filesystem::path& case_file, const std::vector<std::string>& overrides,
                 const std::filesystem::path& cache_dir);

/// Same, without touching gmsh: gauge planes are left empty (used by `analytic` and tests).
Scene load_scene_without_geometry(const std::filesystem::path& case_file,
                                  const std::vector<std::string>& overrides);

/// The default mesh cache folder: $SB_CACHE_DIR or ~/.cache/shockbench.
std::filesystem::path default_cache_dir();

} // namespace sb
