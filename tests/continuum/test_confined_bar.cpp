// The verification scene cases/verification/confined_bar.toml (copper at 385 m/s on quasi-static
// marble with a PMMA backing, all elastic, rollers: uniaxial strain) at reduced cross-section,
// against the exact layered 1D solution of the workbench (workbench/reference/scene_reference.hpp),
// which is itself checked against the hand values 3.30 GPa and 1.53 GPa.
#include "continuum_test_support.hpp"
#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/reference/scene_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sb::continuum {
namespace {

sb::MethodResult run_bar(const std::vector<std::string>& overrides,
                         sb::Scene* scene_out = nullptr) {
  const sb::Scene scene = testing::confined_bar(overrides);
  if (scene_out) *scene_out = scene;
  auto solver = testing::set_up(scene);
  return testing::run(*solver, scene);
}

// One run serves the plateau and the wave-speed checks: h = 0.125 mm (8 x 8 x 200 cells), with the
// artificial viscosity on. It is zero in a uniform state, so it cannot bias a plateau; without it
// the undamped step front rings by +-20 % (Gibbs overshoot plus the dispersion of the lumped-mass
// scheme), which the 5 %-of-peak flatness band of the workbench's plateau rule cannot call flat at
// gauge 2, and which shifts the 50 %-of-peak arrival. With it, the front's numerical speed deficit
// falls like h (1.5 % at 0.5 mm, 0.75 % at 0.25 mm, 0.33 % at 0.125 mm): the viscous front
// spreads to ~sqrt(h) and the lumped-mass scheme delays the short waves in it.
class ConfinedBarFine : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    auto overrides = testing::narrow_bar(1.0, 0.125);
    overrides.push_back("continuum.viscosity=true");
    scene_ = new sb::Scene;
    result_ = new sb::MethodResult(run_bar(overrides, scene_));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete result_;
  }
  static sb::Scene* scene_;
  static sb::MethodResult* result_;
};
sb::Scene* ConfinedBarFine::scene_ = nullptr;
sb::MethodResult* ConfinedBarFine::result_ = nullptr;

TEST_F(ConfinedBarFine, PlateausMatchTheElasticImpedanceMatchWithinOnePercent) {
  const auto ref = sb::scene_reference(*scene_, scene_->output.gauge_interval);
  // The references are the hand values of the issue (Cu -> quasi-static marble 3.30 GPa; into
  // PMMA 1.53 GPa), to their three digits (3.305 and 1.526 unrounded).
  EXPECT_NEAR(ref.gauges[0].plateau_stress, 3.30e9, 0.01e9);
  EXPECT_NEAR(ref.gauges[1].plateau_stress, 1.53e9, 0.01e9);
  for (int g = 0; g < 2; ++g) {
    const auto& name = scene_->gauges[g].name;
    const auto m = sb::analyse_gauge(result_->gauges.time, result_->gauges.column(name));
    const double expected = ref.gauges[g].plateau_stress;
    std::printf("%s: plateau %.4f GPa, exact %.4f GPa, error %+.3f %%\n", name.c_str(),
                m.plateau * 1e-9, expected * 1e-9, 100 * (m.plateau / expected - 1));
    EXPECT_NEAR(m.plateau, expected, 0.01 * expected) << name;
  }
}

TEST_F(ConfinedBarFine, WaveSpeedBetweenTheGaugesWithinHalfAPercentOfCL) {
  const auto& scene = *scene_;
  const auto& r = *result_;
  const double z1 = scene.gauges[0].plane.center[2], z2 = scene.gauges[1].plane.center[2];
  const double t1 = sb::arrival_time(r.gauges.time, r.gauges.column("gauge1"));
  const double t2 = sb::arrival_time(r.gauges.time, r.gauges.column("gauge2"));
  const double c = sb::wave_speed(z1, t1, z2, t2);
  // c_L of quasi-static marble from E, nu, rho of the card (4072 m/s, DESIGN.md).
  const auto& e = scene.bodies[scene.body_index("marble1")].elastic;
  const double rho = scene.bodies[scene.body_index("marble1")].material.density;
  const double c_L = std::sqrt(e.E * (1 - e.nu) / ((1 + e.nu) * (1 - 2 * e.nu) * rho));
  EXPECT_NEAR(c_L, 4072.0, 1.0);
  std::printf("wave speed %.1f m/s, c_L %.1f m/s, error %+.3f %%\n", c, c_L, 100 * (c / c_L - 1));
  EXPECT_NEAR(c, c_L, 0.005 * c_L);
}

/// L1 distance between the computed and the exact gauge histories over the time the exact one
/// holds, relative to |exact| L1 (both sampled on the same 10 ns grid).
double history_error(const sb::MethodResult& r, const sb::SceneReference& ref,
                     const std::string& name) {
  const auto num = r.gauges.column(name), exact = ref.record.column(name);
  double diff = 0, norm = 0;
  for (std::size_t k = 0; k < std::min(num.size(), exact.size()); ++k) {
    if (ref.record.time[k] > ref.valid_until) break;
    diff += std::abs(num[k] - exact[k]);
    norm += std::abs(exact[k]);
  }
  return diff / norm;
}

TEST(ConfinedBar, GaugeHistoryErrorFallsAsTheMeshIsRefined) {
  std::vector<double> e1, e2;
  const std::vector<double> sizes{1.0, 0.5, 0.25, 0.125};
  for (double h : sizes) {
    sb::Scene scene;
    const auto result = run_bar(testing::narrow_bar(1.0, h), &scene);
    const auto ref = sb::scene_reference(scene, scene.output.gauge_interval);
    e1.push_back(history_error(result, ref, "gauge1"));
    e2.push_back(history_error(result, ref, "gauge2"));
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    std::printf("h = %.3f mm: L1 error gauge1 %.4f, gauge2 %.4f", sizes[k], e1[k], e2[k]);
    if (k > 0)
      std::printf("  (observed order %.2f, %.2f)", std::log2(e1[k - 1] / e1[k]),
                  std::log2(e2[k - 1] / e2[k]));
    std::printf("\n");
  }
  // Every halving must reduce the error (a first-order-in-L1 scheme for a step signal converges
  // like h^(1/2)..h^1, so each halving gains at least ~30 %; 10 % is asked for robustness).
  for (std::size_t k = 1; k < sizes.size(); ++k) {
    EXPECT_LT(e1[k], 0.9 * e1[k - 1]) << "gauge1 at h = " << sizes[k];
    EXPECT_LT(e2[k], 0.9 * e2[k - 1]) << "gauge2 at h = " << sizes[k];
  }
}

// Leapfrog with a diagonal mass conserves 1/2 v_{n-1/2}.M v_{n+1/2} + W(u_n) exactly for a linear
// force. The kinematic contact's only loss is the inelastic collision of the lumped node pairs
// when they close, 1/2 mu v^2 (mu: the pairs' reduced masses), which the balance books as the
// contact's dissipation; everything else must balance to round-off. The flyer must stay in
// contact for the whole pulse (no chatter) and leave when the exact 1D solution says the face
// would go into tension.
TEST(ConfinedBar, EnergyIsConservedOverTenThousandStepsWithoutViscosity) {
  sb::Scene scene = testing::confined_bar(testing::narrow_bar(0.5, 0.25));
  ensure_mpi();
  SolverOptions options;
  options.comm = MPI_COMM_SELF;
  auto probe = make_solver(scene, options);
  probe->setup(testing::hex_mesh(scene));
  sb::Scene short_scene = scene; // the exact contact duration (short end time keeps it cheap)
  short_scene.end_time = 6e-6;
  const auto ref = sb::scene_reference(short_scene, 1e-8);
  // Exactly 10 000 steps, many wave transits, stepped here so that every step's balance is read.
  auto solver = make_solver(scene, options);
  solver->setup(testing::hex_mesh(scene));
  const sb::StepOutputs energy_only{false, false, true};
  struct Row {
    double time;
    sb::EnergyBalance e;
    unsigned int closed;
  };
  std::vector<Row> h;
  solver->start(energy_only);
  h.push_back({solver->time(), solver->energy(), solver->closed_pairs()});
  for (int n = 0; n < 10000; ++n) {
    solver->step(energy_only);
    h.push_back({solver->time(), solver->energy(), solver->closed_pairs()});
  }
  const nlohmann::json summary = solver->summary(0.0);
  const double e0 = h.front().e.total();
  double drift = 0, strain_max = 0, t_close = -1, t_open = -1;
  for (const auto& row : h) {
    drift = std::max(drift, std::abs(row.e.total() - e0) / e0);
    strain_max = std::max(strain_max, row.e.stored);
    if (t_close < 0 && row.closed > 0) t_close = row.time;
    if (t_close >= 0 && t_open < 0 && row.closed == 0) t_open = row.time;
  }
  const double v = scene.impact_velocity;
  const double collision_loss = 0.5 * summary["contact_reduced_mass_kg"].get<double>() * v * v;
  std::printf("10000 steps: max |E - E0| / E0 = %.2e (E0 = %.4g J, max strain energy %.3g J); "
              "contact dissipated %.4g J = %.3f x 1/2 mu v^2 = %.3f %% of E0; contact closed "
              "at %.4f us, opened at %.4f us (exact %.4f us)\n",
              drift, e0, strain_max, h.back().e.contact, h.back().e.contact / collision_loss,
              100 * h.back().e.contact / e0, t_close * 1e6, t_open * 1e6, ref.valid_until * 1e6);
  EXPECT_LT(drift, 1e-10);
  EXPECT_GT(strain_max, 0.1 * e0) << "the impact must have converted kinetic energy";
  EXPECT_EQ(h.back().e.numerical, 0.0);
  // The node collisions at closing, and nothing else: within 10 % of 1/2 mu v^2 (the pairs do
  // not all meet exactly at rest / at v, a step's worth of internal force acts on them).
  EXPECT_NEAR(h.back().e.contact, collision_loss, 0.1 * collision_loss);
  EXPECT_LT(h.back().e.contact, 1e-2 * e0);
  ASSERT_TRUE(ref.history.contact_opens);
  EXPECT_NEAR(t_close, ref.impact_time, 2 * probe->dt());
  EXPECT_NEAR(t_open, ref.valid_until, 0.03 * (ref.valid_until - ref.impact_time));
}

} // namespace
} // namespace sb::continuum
