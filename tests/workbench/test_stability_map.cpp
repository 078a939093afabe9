// The stability map's pieces against hand computations: the elastic speed bound of a layer stack
// and the reading of a run's stop, refusal and warning lines.
#include "workbench/analysis/stability_map.hpp"

#include <gtest/gtest.h>

namespace sb {
namespace {

TEST(StabilityMap, ElasticSpeedBoundMultipliesEachStepDownAndTheFreeSurface) {
  // Flyer 4, then 2, 2, 1: only 2 -> 1 is a step down, 2 x 2 / (2 + 1) = 4/3; free surface x 2.
  EXPECT_DOUBLE_EQ(elastic_speed_bound({4, 2, 2, 1}, 100), 100 * 2 * 4.0 / 3.0);
  // A stack that only stiffens: the free surface's 2 alone (the flyer's step is bounded by v0).
  EXPECT_DOUBLE_EQ(elastic_speed_bound({1, 2, 3}, -50), 100);
}

TEST(StabilityMap, ClassifiesStopsRefusalsAndWarningsFromTheRunsOwnLines) {
  const std::string stop =
      "lattice: step 10\nshockbench: run stopped: lattice: unstable at step 1234 (t = 8.03 us): "
      "particle 77 (mesh node 19032, 9 bonds), now at (41, 0, 7) mm, in body 'pmma' |v| = 7900 "
      "m/s exceeds the limit 7700 m/s; advice\n";
  const auto s = classify_run(3, stop, {}, "", 1000);
  EXPECT_EQ(s.outcome, "stopped");
  EXPECT_EQ(s.stop_step, 1234);
  EXPECT_NEAR(s.stop_time_s, 8.03e-6, 1e-15);
  EXPECT_EQ(s.stop_body, "pmma");
  EXPECT_EQ(s.stop_particle, "77");

  const auto c = classify_run(
      3,
      "shockbench: run stopped: continuum: unstable at step 5 (t = 2e-07 s): velocity 1e+05 "
      "m/s at (0.001, 0, 0.002) m (limit ...)\n",
      {}, "", 1000);
  EXPECT_EQ(c.stop_step, 5);
  EXPECT_NEAR(c.stop_time_s, 2e-7, 1e-20);
  EXPECT_EQ(c.stop_particle, "(0.001, 0, 0.002) m");

  const auto r = classify_run(2, "shockbench: error: continuum.cfl = 1: too large\n", {}, "", 1);
  EXPECT_EQ(r.outcome, "refused");
  EXPECT_EQ(r.why, "shockbench: error: continuum.cfl = 1: too large");

  const nlohmann::json finished = {{"energy", {{"balance_error", -0.002}}},
                                   {"max_speed_m_s", 300.0}};
  const std::string gauges = "time_s,gauge1\n0,0\n1e-6,2.5e9\n";
  EXPECT_EQ(classify_run(0, "", finished, gauges, 1000).outcome, "stable");
  EXPECT_EQ(classify_run(0, "shockbench: warning: thin\n", finished, gauges, 1000).outcome,
            "warned");
  EXPECT_EQ(classify_run(0, "", finished, gauges, 200).outcome, "above_bound");
  EXPECT_EQ(classify_run(0, "", finished, "time_s,gauge1\n0,nan\n", 1000).outcome, "failed");
  EXPECT_EQ(classify_run(139, "", {}, "", 1000).outcome, "failed");
}

} // namespace
} // namespace sb
