// The lattice's time step: the Gershgorin bound (lattice.time_step = "bound", the default)
// against the measured omega_max (Lanczos on the bonded springs, "measured"), on a case's lattice
// for realizations 1..R, with the Lanczos estimate's convergence in its number of steps, its
// cost, and the step each mode gives (the case's dt_safety for "bound", 0.9 for "measured") before
// and once every surface particle is in contact (SurfaceContact::flush_bound).
//
// usage: lattice_time_step [CASE=cases/zhao2021/lgg_385.toml] [realizations=3] [max_steps=120]
#include "lattice/lattice_frequency.hpp"
#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_solver.hpp"
#include "workbench/input/case_file.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <vector>

using namespace sb;
using namespace sb::lattice;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

int main(int argc, char** argv) {
  const std::filesystem::path case_file =
      argc > 1 ? argv[1] : SB_SOURCE_DIR "/cases/zhao2021/lgg_385.toml";
  const int realizations = argc > 2 ? std::atoi(argv[2]) : 3;
  const unsigned int max_steps = argc > 3 ? std::atoi(argv[3]) : 120;
  const auto cache = default_cache_dir();
  std::printf("case %s\n", case_file.string().c_str());
  std::printf("%3s %9s %12s | %s | %12s %10s | %22s %22s\n", "r", "particles", "omega_G",
              "Lanczos "
              "omega / omega(max steps) - 1 at 10, 15, 20, 30, 60 steps",
              "G / measured", "setup s", "dt bound (flush)", "dt measured 0.9 (flush)");
  for (int r = 1; r <= realizations; ++r) {
    const Scene scene = load_scene(case_file, {"lattice.realization=" + std::to_string(r)}, cache);
    SceneModel model = build_scene_model(scene, cache, 1);
    if (model.settings.shear_form == ShearForm::paper) {
      std::printf("lattice.shear = \"paper\" has no symmetric stiffness: nothing to measure\n");
      return 2;
    }
    Lattice& L = model.lattice;
    const std::vector<double> ones(L.body_names.size(), 1.0); // the springs as built
    const double top = measured_omega_max(L, model.settings.shear_form, ones, 1, max_steps);
    std::string conv;
    double w30 = 0;
    for (unsigned int k : {10u, 15u, 20u, 30u, 60u}) {
      if (k > max_steps) break;
      const double w = measured_omega_max(L, model.settings.shear_form, ones, 1, k);
      if (k == kLanczosSteps) w30 = w;
      conv += fmt::format("{}{:+.2e}", conv.empty() ? "" : " ", w / top - 1);
    }
    SolverSettings bound = model.settings, measured = model.settings;
    measured.time_step = TimeStepMode::measured;
    measured.dt_safety = 0.9;
    Solver sb(L, make_bond_groups(L, model.laws, model.parameters), model.rollers, bound);
    const double t0 = now();
    Solver sm(L, make_bond_groups(L, model.laws, model.parameters), model.rollers, measured);
    const double t_measured = now() - t0; // the solver's setup with its 30 Lanczos steps
    std::printf("%3d %9zu %12.5g | %s | %12.3f %10.2f | %9.4g (%9.4g) %9.4g (%9.4g) ns\n", r,
                L.particle_count(), sb.gershgorin_bound().omega_max, conv.c_str(),
                sb.gershgorin_bound().omega_max / sm.measured_omega(), t_measured, sb.dt() * 1e9,
                sb.dt_in_flush_contact() * 1e9, sm.dt() * 1e9, sm.dt_in_flush_contact() * 1e9);
    // The 30-step omega must not exceed the max-steps one by more than round-off, nor that
    // the Gershgorin bound (which takes the laws' tangents, >= 1): both are theorems (Rayleigh
    // quotients over nested Krylov spaces; Gershgorin).
    if (w30 > top * (1 + 1e-9) || top > sb.gershgorin_bound().omega_max) {
      std::printf("FAILED: 30-step omega %.8g above %.8g or that above the bound %.8g\n", w30, top,
                  sb.gershgorin_bound().omega_max);
      return 1;
    }
  }
  return 0;
}
