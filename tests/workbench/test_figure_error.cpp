// figure_errors: the signed relative errors of a run's figures against the exact reference's,
// against hand values.
#include "workbench/analysis/figure_error.hpp"

#include <gtest/gtest.h>

namespace sb {
namespace {

TEST(FigureError, PlateauArrivalAndWaveSpeedAgainstHandValues) {
  const nlohmann::json exact = {
      {"gauges",
       {{"gauge1", {{"plateau_window_Pa", 3.3e9}, {"arrival_s", 2.0e-6}}},
        {"gauge2", {{"plateau_window_Pa", 1.5e9}, {"arrival_s", 4.0e-6}}}}},
      {"between_gauges", {{{"wave_speed_m_per_s", 4000.0}}}}};
  const nlohmann::json run = {
      {"gauges",
       {{"gauge1", {{"plateau_window_Pa", 3.333e9}, {"arrival_s", 1.98e-6}}},
        {"gauge2", {{"signal", "none"}}}}}, // a gauge that never rose: no figure, no error
      {"between_gauges", {{{"wave_speed_m_per_s", 4100.0}}}}};
  const nlohmann::json e = figure_errors(exact, run);
  EXPECT_NEAR(e["gauge1"]["plateau"].get<double>(), 0.01, 1e-12);  // 3.333 / 3.3 - 1
  EXPECT_NEAR(e["gauge1"]["arrival"].get<double>(), -0.01, 1e-12); // 1.98 / 2.0 - 1
  EXPECT_FALSE(e.contains("gauge2")) << e.dump();
  EXPECT_NEAR(e["between_gauges"]["wave_speed"].get<double>(), 0.025, 1e-12);
}

} // namespace
} // namespace sb
