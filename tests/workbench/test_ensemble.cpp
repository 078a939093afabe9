// Ensemble statistics over lattice realizations (ensemble.hpp) and the window plateau
// (gauge_analysis.hpp), against hand computations.
#include "workbench/analysis/ensemble.hpp"
#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/base/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb {
namespace {

// An ensemble's wave is the kind most of its runs give, not its first run's.
TEST(Ensemble, WaveKindIsTheMajorityOfTheRuns) {
  const nlohmann::json ramp = {{"kind", "ramp"}, {"why", "rise time grows"}},
                       steady = {{"kind", "steady"}, {"why", "rise time holds"}};
  const nlohmann::json two = ensemble_wave({ramp, steady, steady});
  EXPECT_EQ(two["kind"], "steady"); // 2 of 3, though r1 is a ramp
  EXPECT_EQ(two["why"], "2 of 3 runs steady (ramp, steady, steady); first run: rise time grows");
  EXPECT_EQ(ensemble_wave({steady, ramp})["kind"], "mixed"); // 1 of 2 is no majority
  EXPECT_EQ(ensemble_wave({ramp, ramp, steady, steady})["kind"], "mixed");
  EXPECT_EQ(ensemble_wave({ramp})["kind"], "ramp");
  EXPECT_THROW(ensemble_wave({}), InputError);
}

TEST(Ensemble, StudentQuantilesMatchTheTables) {
  // Tabulated t_{0.975} (any statistics table): 12.706 at 1, 2.365 at 7, 2.042 at 30.
  EXPECT_NEAR(student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t975(7), 2.365, 1e-3);
  EXPECT_NEAR(student_t975(30), 2.042, 1e-3);
  // Past the table, the series: t(40) = 2.021, t(120) = 1.980 (tables), -> 1.960.
  EXPECT_NEAR(student_t975(40), 2.021, 2e-3);
  EXPECT_NEAR(student_t975(120), 1.980, 1e-3);
  EXPECT_NEAR(student_t975(100000), 1.960, 1e-3);
  EXPECT_THROW(student_t975(0), InputError);
}

TEST(Ensemble, MeanSdAndConfidenceIntervalByHand) {
  // 1, 2, 3, 4: mean 2.5, sample variance 5/3, CI = t(3) sd / 2 = 3.182 x 1.29099 / 2.
  const EnsembleStat s = ensemble_stat({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_NEAR(s.ci95, 3.182 * std::sqrt(5.0 / 3.0) / 2, 1e-12);
  const EnsembleStat one = ensemble_stat({7});
  EXPECT_EQ(one.mean, 7);
  EXPECT_EQ(one.sd, 0);
  EXPECT_EQ(one.ci95, 0);
  EXPECT_THROW(ensemble_stat({}), InputError);
}

TEST(Ensemble, FiguresKeepTheirShapeAndNameWhatARunLacks) {
  const nlohmann::json a = {{"gauge1", {{"peak_Pa", 1.0}, {"plateau_window_Pa", 3.0}}},
                            {"gauge2", {{"peak_Pa", 2.0}, {"signal", "ok"}}}};
  const nlohmann::json b = {{"gauge1", {{"peak_Pa", 3.0}}},
                            {"gauge2", {{"peak_Pa", 4.0}, {"signal", "ok"}}}};
  const nlohmann::json e = ensemble_figures({a, b});
  EXPECT_DOUBLE_EQ(e["gauge1"]["peak_Pa"]["mean"].get<double>(), 2.0);
  EXPECT_EQ(e["gauge1"]["peak_Pa"]["values"], nlohmann::json({1.0, 3.0}));
  EXPECT_EQ(e["gauge1"]["missing"], nlohmann::json({"plateau_window_Pa"}));
  EXPECT_EQ(e["gauge2"]["signal"], "ok");
  const nlohmann::json m = ensemble_means(e);
  EXPECT_DOUBLE_EQ(m["gauge2"]["peak_Pa"].get<double>(), 3.0);
  EXPECT_FALSE(m["gauge1"].contains("missing"));
  // Arrays (the between-gauges pairs) are averaged entry by entry.
  const nlohmann::json p = ensemble_figures(
      {nlohmann::json::array({{{"c", 1.0}}}), nlohmann::json::array({{{"c", 2.0}}})});
  EXPECT_DOUBLE_EQ(p[0]["c"]["mean"].get<double>(), 1.5);
}

TEST(Ensemble, EnvelopeOfRecordsOnTheirCommonTimes) {
  // Two ramps s = t and s = 2 t on different sample times; the grid runs over their overlap.
  GaugeRecord a, b;
  a.names = b.names = {"g"};
  a.stress = b.stress = {{}};
  for (int k = 0; k <= 10; ++k)
    a.add_row(0.1 * k, {0.1 * k});
  for (int k = 0; k <= 4; ++k)
    b.add_row(0.2 + 0.2 * k, {2 * (0.2 + 0.2 * k)});
  const RecordEnvelope e = record_envelope({a, b}, 0.1);
  ASSERT_EQ(e.mean.time.size(), 9u); // 0.2, 0.3, ..., 1.0
  EXPECT_NEAR(e.mean.time.front(), 0.2, 1e-15);
  EXPECT_NEAR(e.mean.time.back(), 1.0, 1e-12);
  for (std::size_t k = 0; k < e.mean.time.size(); ++k) {
    const double t = e.mean.time[k];
    EXPECT_NEAR(e.mean.stress[0][k], 1.5 * t, 1e-12);
    EXPECT_NEAR(e.low.stress[0][k], t, 1e-12);
    EXPECT_NEAR(e.high.stress[0][k], 2 * t, 1e-12);
  }
  GaugeRecord other = a;
  other.names = {"h"};
  EXPECT_THROW(record_envelope({a, other}, 0.1), InputError);
}

TEST(GaugeAnalysis, WindowPlateauIsTheMedianOverItsWindowAndShowsARamp) {
  // A step to 2 at t = 1 held for T = 10: the window [2.5, 9] holds only the plateau.
  std::vector<double> t, step, ramp;
  for (int k = 0; k <= 200; ++k) {
    t.push_back(0.1 * k);
    step.push_back(t.back() >= 1 && t.back() < 11 ? 2.0 : 0.0);
    // A slow linear rise to 2 over 10 time units: its median over [1 + 1.5, 1 + 8] is the value
    // at the window's middle t = 5.75, 0.2 x (5.75 - 1) = 0.95, where the flattest-run plateau
    // would report a value near 2.
    ramp.push_back(std::min(2.0, std::max(0.0, 0.2 * (t.back() - 1))));
  }
  EXPECT_DOUBLE_EQ(window_plateau(t, step, 1.0, 10.0), 2.0);
  EXPECT_NEAR(window_plateau(t, ramp, 1.0, 10.0), 0.95, 0.02);
  EXPECT_THROW(window_plateau(t, step, 1.0, 0.0), InputError);
  EXPECT_THROW(window_plateau(t, step, 50.0, 10.0), InputError);
}

} // namespace
} // namespace sb
