// `shockbench check` on the confined bar: the lattice's sizes and time step without a run. (The
// bar's accuracy against the exact solution is an ensemble over realizations:
// tests/cli/test_lattice_ensemble.cpp and bench/lattice_convergence.)
#include "lattice/lattice_run.hpp"
#include "lattice_test_support.hpp"
#include "workbench/input/case_file.hpp"

#include <gtest/gtest.h>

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
