// Lattice figures as ensembles (issue 11): `shockbench run --realizations 12` on the wide confined
// bar (cases/verification/confined_bar_wide.toml, 12 mm wide, gauges of 4 mm radius) at
// d = 1 mm with the shipped defaults, against the exact elastic impedance match.
//
// Figures: the window plateau (median over 15-80 % of the flyer's round trip after the 50 %
// arrival, gauge_analysis.hpp) at both gauges and the wave speed between them, each as the mean
// over the realizations with its 95 % CI. Measured with these defaults (README, "Lattice
// accuracy"): gauge 1 +2.2 % (CI 0.9 %), gauge 2 +12.9 % (CI 1.6 %), wave speed +5.3 % (CI 1.1 %).
// Gauge 1 and every CI meet the d = 1 mm targets (3 %, CI below 2 %); gauge 2 and the wave
// speed do not: gauge 2 sits on the marble-PMMA interface, where at d = 1 mm the transmitted
// front overshoots (a dispersive lattice's step response; the window median takes the overshoot
// in) and its 50 % arrival comes early (with marble behind gauge 2 instead of PMMA the same
// ensemble gives +3.1 % and a wave speed of -1.7 %). Both errors fall with d
// (bench/lattice_convergence). Their bounds below are the measured means plus about one CI, so a
// regression of the lattice, the contact or the gauge fails them.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "workbench/output/gauge_record.hpp"

namespace fs = std::filesystem;

namespace {
const fs::path root = SB_SOURCE_DIR;
const fs::path exe = fs::path(SB_BINARY_DIR) / "shockbench";

// c_L of quasi-static marble by hand: M = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = 40 GPa x 0.8 / 0.72
// = 44.444 GPa, c_L = sqrt(M / 2680 kg/m^3) = 4072.3 m/s.
const double kMarbleCL = std::sqrt(40e9 * 0.8 / (1.2 * 0.6) / 2680.0);
} // namespace

TEST(LatticeEnsemble, WideBarAtOneMillimetreGivesMeansWithTheirConfidenceIntervals) {
  const fs::path out = fs::temp_directory_path() / "sb_lattice_ensemble";
  fs::remove_all(out);
  const std::string cmd = exe.string() + " run " +
                          (root / "cases/verification/confined_bar_wide.toml").string() +
                          " --method lattice --realizations 12 --threads 1 --quiet --out " +
                          out.string() + " > " + (out.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const nlohmann::json& e = s["methods"]["lattice"]["ensemble"];
  ASSERT_EQ(e["realizations"], nlohmann::json({1, 12}));

  struct Figure {
    const char* name;
    nlohmann::json stat;
    double exact, bound;
  };
  const Figure figures[] = {
      {"gauge 1 plateau", e["gauges"]["gauge1"]["plateau_window_Pa"],
       s["exact"]["gauges"]["gauge1"]["plateau_Pa"].get<double>(), 0.03},
      {"gauge 2 plateau", e["gauges"]["gauge2"]["plateau_window_Pa"],
       s["exact"]["gauges"]["gauge2"]["plateau_Pa"].get<double>(), 0.15},
      {"wave speed", e["between_gauges"][0]["wave_speed_m_per_s"], kMarbleCL, 0.07},
  };
  for (const Figure& f : figures) {
    const double mean = f.stat["mean"].get<double>(), ci = f.stat["ci95_half_width"].get<double>();
    std::printf("[lattice ensemble d = 1 mm, 12 realizations] %s: mean %+.2f %% of exact, 95 %% CI "
                "+-%.2f %%, "
                "runs:",
                f.name, 100 * (mean / f.exact - 1), 100 * ci / f.exact);
    for (const auto& v : f.stat["values"])
      std::printf(" %+.2f", 100 * (v.get<double>() / f.exact - 1));
    std::printf("\n");
    ASSERT_EQ(f.stat["values"].size(), 12u) << f.name;
    EXPECT_NEAR(mean / f.exact, 1.0, f.bound) << f.name;
    EXPECT_LT(ci / f.exact, 0.02) << f.name; // the CI target at d = 1 mm
  }
  // The summary's plain figure is the ensemble mean.
  EXPECT_DOUBLE_EQ(s["methods"]["lattice"]["gauges"]["gauge1"]["plateau_window_Pa"].get<double>(),
                   figures[0].stat["mean"].get<double>());

  // Each realization wrote its own run; the mean history lies inside the envelope.
  for (int r = 1; r <= 12; ++r)
    EXPECT_TRUE(fs::exists(out / "lattice" / ("r" + std::to_string(r)) / "gauges.csv")) << r;
  const sb::GaugeRecord mean = sb::read_gauge_csv(out / "lattice" / "gauges.csv");
  const sb::GaugeRecord low = sb::read_gauge_csv(out / "lattice" / "gauges_low.csv");
  const sb::GaugeRecord high = sb::read_gauge_csv(out / "lattice" / "gauges_high.csv");
  ASSERT_EQ(mean.time, low.time);
  ASSERT_EQ(mean.time, high.time);
  double widest = 0;
  for (std::size_t g = 0; g < mean.names.size(); ++g)
    for (std::size_t k = 0; k < mean.time.size(); ++k) {
      EXPECT_LE(low.stress[g][k], mean.stress[g][k] * (1 + 1e-12) + 1e-3);
      EXPECT_GE(high.stress[g][k], mean.stress[g][k] * (1 - 1e-12) - 1e-3);
      widest = std::max(widest, high.stress[g][k] - low.stress[g][k]);
    }
  EXPECT_GT(widest, 0.0); // the realizations differ
}
