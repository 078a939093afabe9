// Fits used by sweeps, against data built from known lines and power laws.
#include "workbench/analysis/sweep_analysis.hpp"
#include "workbench/output/sweep_report.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace sb;

namespace {
std::string fmt_mm(double mm) {
  return std::to_string(mm) + " mm";
}
} // namespace

TEST(SweepAnalysis, LineFitRecoversCopperHugoniot) {
  // Points on Us = 3940 + 1.49 up (LASL copper) are fitted exactly, with zero standard error.
  std::vector<double> up{100, 200, 300, 400, 500}, Us;
  for (double u : up)
    Us.push_back(3940 + 1.49 * u);
  const LineFit f = fit_line(up, Us);
  EXPECT_NEAR(f.intercept, 3940, 1e-9);
  EXPECT_NEAR(f.slope, 1.49, 1e-12);
  EXPECT_NEAR(f.slope_error, 0, 1e-9);
}

TEST(SweepAnalysis, LineFitStandardErrorsMatchHandComputation) {
  // x = 0,1,2,3, y = 0,1,1,3: Sxx = 5, Sxy = 4.5 -> slope 0.9, intercept 1.25 - 1.35 = -0.1;
  // residuals 0.1, 0.2, -0.7, 0.4 -> RSS = 0.70, s^2 = 0.35 -> se(slope) = sqrt(0.35 / 5),
  // se(intercept) = sqrt(s^2 sum x^2 / (n Sxx)) = sqrt(0.35 x 14 / 20).
  const LineFit f = fit_line({0, 1, 2, 3}, {0, 1, 1, 3});
  EXPECT_NEAR(f.slope, 0.9, 1e-12);
  EXPECT_NEAR(f.intercept, -0.1, 1e-12);
  EXPECT_NEAR(f.slope_error, std::sqrt(0.07), 1e-12);
  EXPECT_NEAR(f.intercept_error, std::sqrt(0.35 * 14 / 20), 1e-12);
}

TEST(SweepAnalysis, ConvergenceOrderOfAPowerLaw) {
  std::vector<double> h{2, 1, 0.5, 0.25}, e;
  for (double x : h)
    e.push_back(0.3 * std::pow(x, 1.5));
  EXPECT_NEAR(convergence_order(h, e).slope, 1.5, 1e-12);
}

TEST(SweepAnalysis, CostAtErrorInterpolatesLogLog) {
  // error = 1/time: the cost of error 0.02 is 50 s, between runs at 10 s (0.1) and 100 s (0.01).
  EXPECT_NEAR(*cost_at_error({10, 100, 1000}, {0.1, 0.01, 0.001}, 0.02), 50.0, 1e-9);
  EXPECT_FALSE(cost_at_error({10, 100}, {0.1, 0.05}, 0.01).has_value());
  EXPECT_NEAR(*cost_at_error({10, 100}, {0.005, 0.001}, 0.01), 10.0, 1e-12);
}

// The Hugoniot study fits Us = C0 + s up on the steady points only and lists the others with why.
TEST(SweepStudies, HugoniotFitUsesSteadyPointsAndListsTheDroppedOnes) {
  std::vector<nlohmann::json> rows;
  // Three steady points on Us = 2600 + 1.5 up, one ramp point far off the line.
  const double up[4] = {200, 400, 600, 300};
  const char* wave[4] = {"steady", "steady", "steady", "ramp"};
  for (int k = 0; k < 4; ++k)
    rows.push_back({{"impact.velocity", std::to_string(int(2 * up[k])) + " m/s"},
                    {"method", "continuum"},
                    {"hugoniot.up_m_per_s", up[k]},
                    {"hugoniot.Us_m_per_s", k < 3 ? 2600 + 1.5 * up[k] : 5000.0},
                    {"hugoniot.stress_Pa", 1e9},
                    {"hugoniot.wave", wave[k]},
                    {"hugoniot.wave_why", "rise time grows"}});
  const auto s = sb::sweep_studies(rows, {{"impact.velocity", {}}});
  ASSERT_TRUE(s.contains("hugoniot"));
  const auto& g = s["hugoniot"].begin().value();
  ASSERT_TRUE(g["fit"].contains("C0_m_per_s")) << g.dump();
  EXPECT_NEAR(g["fit"]["C0_m_per_s"].get<double>(), 2600, 1e-6); // exact line through 3 points
  EXPECT_NEAR(g["fit"]["s"].get<double>(), 1.5, 1e-9);
  EXPECT_EQ(g["fit"]["points"].get<int>(), 3);
  ASSERT_EQ(g["dropped"].size(), 1u);
  EXPECT_EQ(g["dropped"][0]["why"], "ramp wave: rise time grows");
}

// The resolution study reads each row's plateau and arrival errors (mean |error| over the
// gauges) beside the history error: a first-order plateau error e = h (h in m x 10, so 2 % at
// 2 mm, 1 % at 1 mm, 0.5 % at 0.5 mm) at wall time 1 / h^3 gives order 1 and the wall time at
// 1 % error exactly the 1 mm run's (1e-9 / h^3 = 1 s at h = 1 mm).
TEST(SweepStudies, ResolutionStudyReadsThePlateauAndArrivalErrors) {
  std::vector<nlohmann::json> rows;
  for (double h_mm : {2.0, 1.0, 0.5}) {
    const double h = h_mm * 1e-3;
    rows.push_back({{"continuum.mesh_size", fmt_mm(h_mm)},
                    {"method", "continuum"},
                    {"wall_time_s", 1e-9 / (h * h * h)},
                    {"gauge1.plateau_error", -10 * h},
                    {"gauge2.plateau_error", 10 * h}, // the mean of |e| over the gauges: 10 h
                    {"gauge1.arrival_error", 0.5 * 10 * h},
                    {"gauge2.arrival_error", 1.5 * 10 * h},
                    {"wave_speed_error", -0.2 * h}});
  }
  const auto s = sb::sweep_studies(rows, {{"continuum.mesh_size", {}}});
  ASSERT_TRUE(s.contains("resolution")) << s.dump();
  const auto& g = s["resolution"].begin().value();
  ASSERT_TRUE(g.contains("plateau_error")) << g.dump();
  EXPECT_NEAR(g["plateau_error"]["observed_order"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(g["plateau_error"]["wall_time_at_error"]["1%"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(g["plateau_error"]["wall_time_at_error"]["5%"].get<double>(), 0.125); // the 2 mm run
  EXPECT_NEAR(g["arrival_error"]["observed_order"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(g["points"][1]["wave_speed_error"].get<double>(), 2e-4, 1e-15);
  EXPECT_FALSE(g.contains("observed_order")) << "no history errors in these rows";
}

TEST(SweepCsv, QuotesTextThatHoldsCommasAndQuotes) {
  // The wave classifier's reasons hold commas; unquoted they shifted every later column.
  const std::vector<nlohmann::json> rows{
      {{"run", "a"}, {"why", "a precursor, then the main wave"}, {"Us", 4316.5}},
      {{"run", "b"}, {"why", "said \"steady\""}}};
  // (Columns in the rows' key order: nlohmann::json objects keep keys sorted.)
  EXPECT_EQ(sweep_csv(rows), "Us,run,why\n"
                             "4316.5,a,\"a precursor, then the main wave\"\n"
                             ",b,\"said \"\"steady\"\"\"\n");
}
