#include "coupling/coupled_run.hpp"

#include "continuum/continuum_run.hpp"
#include "coupling/coupled_model.hpp"
#include "lattice/lattice_run.hpp"
#include "workbench/run/driver.hpp"

namespace sb::coupling {

void validate(const Scene& scene) {
  lattice::validate(scene);
  continuum::validate(scene);
}

MethodResult run(const Scene& scene, const RunContext& ctx) {
  CoupledModel model(scene, ctx.cache_dir, ctx.threads, ctx.out_dir, ctx.progress);
  model.setup();
  return run_model(model, run_settings(scene, ctx));
}

} // namespace sb::coupling
