// Verification on cases/verification/confined_bar.toml (issue 3): copper at 385 m/s on marble
// with a PMMA backing, rollers on every lateral face, so the exact layered 1D history holds.
// At reduced cost (d = 0.8 and 0.4 mm): plateau at both gauges within 3 % of the elastic
// impedance match (3.30 GPa in marble, 1.53 GPa transmitted into PMMA), wave speed between the
// gauges within 2 % of c_L = 4072 m/s, and the history error falling as d halves.
//
// These run with alpha_mode = "relaxed" (relaxed_calibration.hpp): with the affine `local`
// mapping the lattice's long-wavelength modulus is ~9 % below the card (non-affine relaxation of
// the random tet lattice) and the wave speed ~3-4 % slow; that figure is printed, not asserted.
#include "lattice/lattice_run.hpp"
#include "lattice_test_support.hpp"
#include "workbench/case_file.hpp"
#include "workbench/history_error.hpp"
#include "workbench/run_summary.hpp"
#include "workbench/scene_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::lattice {
namespace {

struct BarResult {
  double plateau_error[2] = {0, 0};
  double speed_error = 0;
  double history_error[2] = {0, 0};
  double energy_error = 0;
};

BarResult run_bar(double d_mm, const std::string& alpha) {
  const auto cache = std::filesystem::path(SB_BINARY_DIR) / "test_mesh_cache";
  Scene scene = load_scene(test::source_dir() / "cases/verification/confined_bar.toml",
                           {"lattice.particle_size=" + std::to_string(d_mm) + " mm"}, cache);
  scene.lattice.alpha_mode = alpha;
  const SceneReference ref = scene_reference(scene, 1e-9);
  RunContext ctx;
  ctx.out_dir = std::filesystem::path(SB_BINARY_DIR) / "test_out" / "confined_bar";
  ctx.cache_dir = cache;
  ctx.threads = 1; // the CI machine is shared; OpenMP barriers suffer when oversubscribed
  ctx.progress = false;
  const MethodResult r = run(scene, ctx);
  const auto fig = gauge_figures(scene, r.gauges);
  BarResult b;
  for (int g = 0; g < 2; ++g) {
    b.plateau_error[g] = fig["gauges"][r.gauges.names[g]]["plateau_Pa"].get<double>() /
                             ref.gauges[g].plateau_stress -
                         1;
    // ref.record ends where the exact solution stops holding (valid_until).
    b.history_error[g] = history_errors(ref.record, r.gauges).at(r.gauges.names[g]);
  }
  b.speed_error = fig["between_gauges"][0]["wave_speed_m_per_s"].get<double>() /
                      ref.layers[1].longitudinal_speed -
                  1;
  b.energy_error = r.summary["energy"]["balance_error"].get<double>();
  std::printf("[confined bar d=%.2f mm alpha=%s] plateau %+.2f %% / %+.2f %%, wave speed %+.2f %%, "
              "L2 history %.4f / %.4f, energy balance %+.2e\n",
              d_mm, alpha.c_str(), 100 * b.plateau_error[0], 100 * b.plateau_error[1],
              100 * b.speed_error, b.history_error[0], b.history_error[1], b.energy_error);
  return b;
}

TEST(ConfinedBar, PlateauWaveSpeedAndConvergence) {
  const BarResult coarse = run_bar(0.8, "relaxed");
  const BarResult fine = run_bar(0.4, "relaxed");
  for (int g = 0; g < 2; ++g) {
    EXPECT_NEAR(fine.plateau_error[g], 0.0, 0.03) << "gauge " << g + 1;
    EXPECT_LT(fine.history_error[g], coarse.history_error[g]) << "gauge " << g + 1;
  }
  EXPECT_NEAR(fine.speed_error, 0.0, 0.02);
  // Elastic bodies, penalty contact: energy kept to the penalty contact's accuracy (1 %; the
  // contact is not exactly conservative where a particle slides off a face's edge).
  EXPECT_LT(std::abs(fine.energy_error), 0.01);
  std::printf("[confined bar] observed order of the L2 history error (d = 0.8 -> 0.4 mm): %.2f / "
              "%.2f\n",
              std::log(coarse.history_error[0] / fine.history_error[0]) / std::log(2.0),
              std::log(coarse.history_error[1] / fine.history_error[1]) / std::log(2.0));
  run_bar(0.4, "local"); // reported: the affine mapping's slower wave
}

} // namespace
} // namespace sb::lattice

namespace sb::lattice {
namespace {

// `shockbench check` sizes: describe() builds the lattice without running it.
TEST(Describe, GivesTheLatticeSizesAndTimeStep) {
  const auto cache = std::filesystem::path(SB_BINARY_DIR) / "test_mesh_cache";
  const Scene scene = load_scene(test::source_dir() / "cases/verification/confined_bar.toml",
                                 {"lattice.particle_size=0.8 mm"}, cache);
  const nlohmann::json j = describe(scene, cache);
  EXPECT_GT(j["particles"].get<long>(), 1000);
  EXPECT_GT(j["bonds"].get<long>(), 5 * j["particles"].get<long>());
  EXPECT_EQ(j["bodies"].size(), scene.bodies.size());
  EXPECT_EQ(j["bonded_components"].get<int>(), 2); // the flyer and the bonded specimen stack
  EXPECT_GT(j["time_step"]["dt_s"].get<double>(), 0.0);
  EXPECT_GT(j["rollers"]["particles"].get<long>(), 0);
}

} // namespace
} // namespace sb::lattice
