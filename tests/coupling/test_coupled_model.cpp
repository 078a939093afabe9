// The coupled run in 3D (coupled_model.hpp) on its verification scene, the confined bar with the
// lattice in the flyer and marble1 and the continuum beyond (cases/verification/
// confined_bar_coupled.toml): the ties hold, the energy is kept, the gauges sit on their sides
// and the plateaus match the exact layered history (an independent closed form).
#include "coupling/coupled_model.hpp"
#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/reference/scene_reference.hpp"
#include "workbench/run/driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace sb::coupling {
namespace {

const std::filesystem::path cache =
    std::filesystem::path(SB_BINARY_DIR) / "test-cache" / "coupling";

Scene coupled_bar(const std::vector<std::string>& overrides = {}) {
  return load_scene(std::filesystem::path(SB_SOURCE_DIR) /
                        "cases/verification/confined_bar_coupled.toml",
                    overrides, cache);
}

struct CoupledRun {
  MethodResult result;
  double mismatch = 0;
  std::size_t ties = 0;
};

CoupledRun run_coupled(const Scene& s) {
  CoupledModel model(s, cache, 1);
  model.setup();
  CoupledRun r;
  RunContext quiet;
  quiet.progress = false;
  r.result = run_model(model, run_settings(s, quiet));
  r.mismatch = model.tie_mismatch();
  r.ties = model.ties();
  return r;
}

// One run, several checks (a run is a second and a half).
TEST(CoupledModel, ConfinedBarCarriesTheWaveThroughTheOverlap) {
  const Scene s = coupled_bar();
  const CoupledRun r = run_coupled(s);
  const nlohmann::json& j = r.result.summary;
  EXPECT_GT(r.ties, 100u);
  // Both sides start at rest in the overlap and every step's v(n+1/2) is projected onto the
  // ties, so u_particle - N u_nodes is the sum of the projections' residuals: the LDLT solve's
  // round-off on velocities of ~10 m/s over ~200 steps of ~28 ns, ~1e-12 m; 1e-9 m is 1e-5 of
  // the displacement there (~1e-4 m) and far below a missing projection (~1e-6 m in one step).
  EXPECT_LT(r.mismatch, 1e-9);
  // The multipliers do no work (both half-step velocities satisfy the ties), so the energy
  // balance is the two methods' own: the penalty contact's and the leapfrog's O(dt^2) terms,
  // which the full lattice on this bar keeps to ~1e-4 as well; 1e-3 would show a leak.
  EXPECT_LT(std::abs(j["energy"]["balance_error"].get<double>()), 1e-3);
  EXPECT_EQ(j["coupling"]["gauge_sides"]["gauge1"], "lattice");
  EXPECT_EQ(j["coupling"]["gauge_sides"]["gauge2"], "continuum");
  EXPECT_EQ(j["coupling"]["untied_overlap_particles"].get<long>(), 0);

  // The plateaus against the exact layered history. Measured on this lattice (realization 1,
  // d = 1 mm): gauge 1 +4.4 %, gauge 2 +3.1 %, where the full lattice of this size is +0.5 % and
  // +25 % (its own error at gauge 2, 6 bonds across the bar) and the continuum alone -0.3 % and
  // -1.8 %. The bounds (6 %) hold this realization's figures with room for round-off, and fail
  // for an interface that reflects (a thin overlap of 2 d gives +7.2 % at gauge 1) or a gauge 2
  // the lattice error reaches.
  const SceneReference ref = scene_reference(s, 1e-9);
  ASSERT_TRUE(ref.available());
  for (const auto& g : ref.gauges) {
    const auto column = r.result.gauges.column(g.name);
    const double plateau = plateau_stress(r.result.gauges.time, column);
    EXPECT_NEAR(plateau / g.plateau_stress, 1.0, 0.06) << g.name;
  }
}

// The snapshots: both regions as parts 0 and 1 of one series in coupled.pvd, every file it
// names written.
TEST(CoupledModel, SnapshotsShowBothRegionsAsOneSeries) {
  const Scene s = coupled_bar({"output.snapshot_interval=\"2 us\""});
  const auto out = std::filesystem::path(SB_BINARY_DIR) / "test-coupled-snapshots";
  std::filesystem::remove_all(out);
  CoupledModel model(s, cache, 1, out);
  model.setup();
  RunContext quiet;
  quiet.progress = false;
  run_model(model, run_settings(s, quiet));
  std::ifstream pvd(out / "coupled.pvd");
  ASSERT_TRUE(pvd) << "no coupled.pvd";
  const std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  std::size_t parts[2] = {0, 0};
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::size_t end = text.find("/>", at);
    const std::string entry = text.substr(at, end - at);
    const bool lattice = entry.find("part=\"0\"") != std::string::npos;
    ++parts[lattice ? 0 : 1];
    const std::size_t f = entry.find("file=\"") + 6;
    const std::string file = entry.substr(f, entry.find('"', f) - f);
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
    EXPECT_NE(file.find(lattice ? "lattice_" : "continuum_"), std::string::npos) << entry;
  }
  // 0, 2, 4 and 6 us: four snapshots of each region.
  EXPECT_EQ(parts[0], 4u);
  EXPECT_EQ(parts[1], 4u);
}

// Without a [coupling] table there is nothing to cut: the model says so, naming the case.
TEST(CoupledModel, RefusesACaseWithoutCoupling) {
  const Scene s = load_scene(
      std::filesystem::path(SB_SOURCE_DIR) / "cases/verification/confined_bar.toml", {}, cache);
  CoupledModel model(s, cache, 1);
  try {
    model.setup();
    FAIL() << "setup accepted a case without [coupling]";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("confined_bar.toml: --method coupled needs a [coupling] table"),
        std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace sb::coupling
