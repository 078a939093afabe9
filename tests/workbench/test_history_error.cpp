// The history error every sweep and verification reports, against closed forms.
#include "workbench/analysis/history_error.hpp"
#include "workbench/base/error.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace sb;

TEST(HistoryError, ScaledSignalHasTheScaleAsError) {
  // s = 1.1 r  =>  ||s - r|| / ||r|| = 0.1 exactly (up to rounding).
  std::vector<double> t, r, s;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(k * 1e-9);
    r.push_back(std::sin(k * 0.01) + 2.0);
    s.push_back(1.1 * r.back());
  }
  EXPECT_NEAR(relative_l2_error(t, s, t, r), 0.1, 1e-12);
}

TEST(HistoryError, LateStepGivesSquareRootOfDelayFraction) {
  // Reference: unit step at 1 us, observed to 3 us (on-time T = 2 us), sampled every 10 ps.
  std::vector<double> rt, r;
  for (int k = 0; k <= 300000; ++k) {
    rt.push_back(k * 1e-11);
    r.push_back(rt.back() >= 1e-6 ? 1.0 : 0.0);
  }
  // The same step 0.02 us late on the same grid: error^2 = delay / T = 0.01 -> 0.1 (to the
  // 1e-11 / 0.02e-6 = 5e-4 relative of the sampling).
  std::vector<double> s_fine;
  for (double t : rt)
    s_fine.push_back(t >= 1.02e-6 ? 1.0 : 0.0);
  EXPECT_NEAR(relative_l2_error(rt, s_fine, rt, r), 0.1, 1e-3);
  // A step at 1.015 us sampled every 10 ns is interpolated as a ramp from 1.01 to 1.02 us:
  // error^2 = (0.01 + 0.01 / 3) / 2 (a full miss for 10 ns, then (1 - w)^2 over the ramp).
  std::vector<double> t, s;
  for (int k = 0; k <= 300; ++k) {
    t.push_back(k * 1e-8);
    s.push_back(t.back() >= 1.015e-6 ? 1.0 : 0.0);
  }
  EXPECT_NEAR(relative_l2_error(t, s, rt, r), std::sqrt((0.01 + 0.01 / 3) / 2), 1e-3);
}

TEST(HistoryError, RefusesDisjointOrZeroReference) {
  const std::vector<double> t{0, 1}, s{1, 1}, rt{2, 3}, zero{0, 0};
  EXPECT_THROW(relative_l2_error(t, s, rt, s), InputError);
  EXPECT_THROW(relative_l2_error(t, s, t, zero), InputError);
}
