// `shockbench stability` on a reduced scene (the confined bar to 3 us with a 0.2 mm gap, so the
// slowest impact of the grid happens at 2 us; d = 0.6 mm so that no body is under 3 particle
// sizes at the case's own settings): the small grid of both methods, as CI
// runs it. Asserted: no NaN anywhere, every run finished, or stopped with exit 3 and a "where"
// line, or was refused with exit 2 and one line; the case's own settings are stable in both
// methods and keep energy within 1 %.
#include "cli_support.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>

namespace fs = std::filesystem;

TEST(StabilityMap, SmallGridOfTheBarHasNoNaNAndTheDefaultsAreStable) {
  const fs::path out = fs::path(SB_BINARY_DIR) / "test-stability";
  fs::remove_all(out);
  const std::string bar =
      (fs::path(SB_SOURCE_DIR) / "cases/verification/confined_bar.toml").string();
  const auto r = sb::test::shockbench(
      "stability " + bar + " --out " + out.string() +
      " --set time.end=\"3 us\" --set geometry.parameters.gap=\"0.2 mm\" --set "
      "lattice.particle_size=\"0.6 mm\" --jobs 2");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& rows = summary["rows"];
  ASSERT_GE(rows.size(), 20u); // 5 maps of 4-6 cells
  std::ifstream csv(out / "stability.csv");
  std::string line;
  std::size_t csv_lines = 0;
  while (std::getline(csv, line))
    ++csv_lines;
  EXPECT_EQ(csv_lines, rows.size() + 1); // header + one row per cell (no field spans lines)

  std::set<std::string> defaults_seen;
  for (const auto& row : rows) {
    const std::string outcome = row["outcome"], why = row["why"];
    SCOPED_TRACE(row.dump());
    const double v0 = row["y_key"] == "impact.velocity" ? std::stod(row["y"].get<std::string>())
                                                        : 385; // the bar's, m/s
    EXPECT_NE(outcome, "failed");
    EXPECT_TRUE(row["finite"].get<bool>());
    if (outcome == "stopped") {
      EXPECT_EQ(row["exit_code"], 3);
      EXPECT_GE(row["stop_step"].get<long>(), 0);
      EXPECT_NE(why.find("unstable at step"), std::string::npos);
    } else if (outcome == "refused") {
      EXPECT_EQ(row["exit_code"], 2);
      EXPECT_EQ(why.find('\n'), std::string::npos);
      EXPECT_NE(why.find("shockbench: error: "), std::string::npos);
    } else {
      EXPECT_EQ(row["exit_code"], 0);
      // Every run starts with the flyer at v0, so the fastest particle is at least that fast
      // (an independent floor for the speed the summary reports).
      EXPECT_GE(row["max_speed_m_s"].get<double>(), v0 * (1 - 1e-9));
    }
    if (row.value("defaults", false)) {
      defaults_seen.insert(row["method"].get<std::string>());
      EXPECT_EQ(outcome, "stable");
      // An elastic impact conserves energy exactly; 1 % is the goal for the schemes.
      EXPECT_LT(std::abs(row["balance_error"].get<double>()), 0.01);
      EXPECT_LE(row["max_speed_m_s"].get<double>(), row["speed_bound_m_s"].get<double>());
    }
  }
  EXPECT_EQ(defaults_seen, (std::set<std::string>{"continuum", "lattice"}));
  // cfl 1 puts the continuum's step above 0.95 x 2/omega_max: refused before the run.
  bool cfl_refused = false;
  for (const auto& row : rows)
    if (row["x_key"] == "continuum.cfl" && row["x"] == "1")
      cfl_refused = row["outcome"] == "refused" &&
                    row["why"].get<std::string>().find("continuum.cfl") != std::string::npos;
  EXPECT_TRUE(cfl_refused);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}
