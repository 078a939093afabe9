#include "lattice/lattice_run.hpp"

#include "lattice/lattice_checks.hpp"
#include "lattice/lattice_model.hpp"
#include "lattice/law_parameters.hpp"
#include "workbench/run/driver.hpp"

namespace sb::lattice {
std::vector<std::string> validate(const Scene& scene) {
  for (const auto& b : scene.bodies) // law parameters scale with d; their checks do not
    resolve_law_parameters(b, b.lattice_law.empty() ? "elastic" : b.lattice_law,
                           scene.lattice.particle_size);
  return scene_warnings(scene);
}

nlohmann::json describe(const Scene& scene, const std::filesystem::path& cache_dir) {
  LatticeModel model(scene, cache_dir, 1);
  model.setup();
  return model.description();
}

MethodResult run(const Scene& scene, const RunContext& ctx) {
  LatticeModel model(scene, ctx.cache_dir, ctx.threads, ctx.out_dir, ctx.progress);
  model.setup();
  return run_model(model, run_settings(scene, ctx));
}

} // namespace sb::lattice
