// Constitutive laws against closed forms (Hugoniot of copper through one FE cell, the tri-linear
// hydro-compressive curve of the rock law and its rate form), and bad input / instability
// reporting (one clear line each).
#include "continuum/dof_nodes.hpp"
#include "continuum/law_registry.hpp"
#include "continuum/law_rock.hpp"
#include "continuum/spring_bundle.hpp"
#include "continuum_test_support.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/input/law_pairs.hpp"
#include "workbench/input/material.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sb::continuum {
namespace {

sb::MaterialCard card(const std::string& name) {
  return sb::read_material_card(std::filesystem::path(SB_SOURCE_DIR) / "cases" / "materials" /
                                (name + ".toml"));
}

sb::Body body(const std::string& material, const std::string& law, const std::string& set) {
  sb::Body b;
  b.name = "specimen";
  b.material = card(material);
  b.elastic_set = set;
  b.elastic = b.material.elastic_set(set);
  b.continuum_law = law;
  return b;
}

/// Pressure on copper's Hugoniot at compression eta from the jump conditions directly:
/// eta = up / Us (mass), Us = C0 + s up, P = rho0 Us up (momentum).
double hugoniot_from_jump_conditions(const sb::ShockEos& eos, double rho0, double eta) {
  const double up = eos.C0 * eta / (1 - eos.s * eta);
  return rho0 * (eos.C0 + eos.s * up) * up;
}

TEST(EosJ2, OneCellInUniaxialStrainFollowsTheHugoniotWithinOnePercent) {
  ensure_mpi();
  const double h = 1e-3;
  sb::Mesh mesh;
  mesh.kind = sb::MeshKind::hexahedral;
  for (int k = 0; k < 2; ++k) // gmsh order: bottom face counter-clockwise, then the top face
    for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      mesh.nodes.push_back({x * h, y * h, k * h});
  mesh.cells = {0, 1, 2, 3, 4, 5, 6, 7};
  mesh.cell_body = {0};
  mesh.bodies = {{3, 1, "specimen"}};
  for (double eta : {0.02, 0.05, 0.1, 0.2}) {
    sb::Scene scene;
    scene.bodies = {body("copper", "eos_j2", "dynamic")};
    scene.continuum.viscosity = false;
    scene.continuum.cfl = 0.5; // one free cell: stable only up to cfl 0.67 (the setup checks)
    SolverOptions options;
    options.comm = MPI_COMM_SELF;
    auto solver = make_solver(scene, options);
    solver->setup(mesh);
    NodeTable nodes;
    nodes.build(solver->mapping(), solver->dof_handler());
    Solver::Vector u, v, f;
    for (auto* x : {&u, &v, &f})
      solver->initialize_vector(*x);
    v = 0;
    for (const auto& n : nodes.nodes()) // the top face moves down by eta h: eps_zz = -eta
      if (n.position[2] > 0.5 * h) u(n.dofs[2]) = -eta * h;
    ForceOptions jump; // one step from rest: the Rankine-Hugoniot jump
    jump.commit = true;
    solver->internal_force(u, v, f, jump);
    double top_force = 0;
    for (const auto& n : nodes.nodes())
      if (n.position[2] > 0.5 * h) top_force += f(n.dofs[2]);
    const double sigma_zz = top_force / (h * h); // uniform stress: nodal forces sum to sigma A
    const auto& m = scene.bodies[0].material;
    const double P = hugoniot_from_jump_conditions(*m.eos, m.density, eta);
    const double expected = -(P + 2.0 / 3.0 * *m.strength.yield); // fully plastic deviator
    std::printf("eta = %.2f: sigma_zz = %.4f GPa, Hugoniot -(P_H + 2/3 Y) = %.4f GPa (%+.3f %%)\n",
                eta, sigma_zz * 1e-9, expected * 1e-9, 100 * (sigma_zz / expected - 1));
    EXPECT_NEAR(sigma_zz, expected, 0.01 * std::abs(expected));
  }
}

TEST(EosJ2, SlowCompressionStaysOnTheHugoniotForWeakShocks) {
  // Many small steps follow the isentrope, which departs from the Hugoniot only at third order
  // in eta: at eta = 0.05 the two differ by ~0.2 % for copper, well inside 1 %.
  const auto law = EosJ2Law::from_body(body("copper", "eos_j2", "dynamic"), {});
  EosJ2Law::State st;
  const double eta = 0.05;
  for (int k = 1; k <= 200; ++k) {
    Tensor2 g;
    g[2][2] = -eta * k / 200.0;
    EosJ2Law::State next;
    law.stress(g, st, next, {});
    st = next;
  }
  const auto& m = body("copper", "eos_j2", "dynamic").material;
  const double P = hugoniot_from_jump_conditions(*m.eos, m.density, eta);
  EXPECT_NEAR(st.pressure, P, 0.01 * P);
  EXPECT_GT(st.plastic_work, 0.0);
}

TEST(SpringBundle, IntactBundleIsHookesLawForAnyStrain) {
  // The 21-direction rule integrates the fourth moments of n exactly, so A and B from the Lame
  // constants give Hooke's law for every strain (both signs of B: nu below and above 1/4).
  for (double nu : {0.2, 0.33}) {
    const Lame l = Lame::from(40e9, nu);
    const SpringBundle bundle = SpringBundle::from(l);
    Sym2 eps;
    const double v[6] = {1e-3, -2e-4, 5e-4, 3e-4, -7e-4, 2e-4};
    eps[0][0] = v[0], eps[1][1] = v[1], eps[2][2] = v[2];
    eps[0][1] = v[3], eps[0][2] = v[4], eps[1][2] = v[5];
    std::array<double, kBundleDirections> e;
    SpringBundle::normal_strains(eps, e);
    const Sym2 s = bundle.normal_stress(e) + bundle.shear_stress(eps), h = hooke(l, eps);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j) // the published weights have 10 digits
        EXPECT_NEAR(s[i][j], h[i][j], 1e-8 * l.constrained() * 1e-3) << nu;
  }
}

TEST(RockLaw, HydrostaticCompressionFollowsTheTriLinearCurveAndUnloadsDamaged) {
  // Every direction of the bundle sees eps_n = -kappa / 3 under a hydrostatic strain, and the
  // shear term vanishes, so p = (A / 3) F(kappa / 3) with A / 3 = 3 K: the tri-linear curve of one
  // lattice spring. Marble card: u_c1 = 0.030 mm, u_c2 = 0.100 mm at l = 1 mm -> eps_c1 = 0.03,
  // eps_c2 = 0.1; beta_c1 = 0.1, beta_c2 = 0, lambda_dp = 1 (pure damage).
  const sb::Body b = body("marble", "rock", "quasi_static");
  LawContext ctx;
  ctx.lattice_reference_length = 1e-3;
  const auto law = RockLaw::from_body(b, ctx);
  const double K = law.lame.lambda + 2.0 / 3.0 * law.lame.mu;
  RockLaw::State st;
  auto load = [&](double kappa) {
    Tensor2 g;
    g[0][0] = g[1][1] = g[2][2] = -kappa / 3;
    RockLaw::State next;
    const Sym2 s = law.stress(g, st, next, {});
    st = next;
    EXPECT_NEAR(s[0][0], s[2][2], 1e-9 * K);
    return s[2][2];
  };
  EXPECT_NEAR(load(0.06), -K * 0.06, 1e-9 * K);                    // elastic (c = 0.02)
  EXPECT_NEAR(load(0.15), -3 * K * (0.03 + 0.1 * 0.02), 1e-9 * K); // first branch (c = 0.05)
  EXPECT_NEAR(load(0.45), -3 * K * (0.03 + 0.1 * 0.07), 1e-9 * K); // second branch (0.15)
  const double damage = 1 - (0.03 + 0.1 * 0.07) / 0.15;
  EXPECT_NEAR(law.damage(st), damage, 1e-6);                       // float state
  EXPECT_NEAR(load(0.15), -3 * K * (1 - damage) * 0.05, 1e-6 * K); // secant unloading, no healing
  EXPECT_NEAR(load(0.45), -3 * K * (1 - damage) * 0.15, 1e-6 * K); // reloading to the old maximum
}

TEST(RockLaw, RateFormRaisesTheThresholdsByAlphaRateOverReference) {
  // Hydrostatic compression at 3e3 /s: every direction at c-rate 1e3 /s against rate_ref =
  // v_ref / l = 255 /s with alpha = 0.43: thresholds x 1.686, so at c = 0.05 (beyond the static
  // eps_c1 = 0.03) the point is still elastic.
  const sb::Body b = body("marble", "rock_rate", "quasi_static");
  const auto rate_law = RockRateLaw::from_body(b, {});
  const auto static_law = RockLaw::from_body(b, {});
  const double rate = 3e3, dt = 1e-9;
  RockRateLaw::State sr;
  RockLaw::State ss;
  Sym2 s_rate, s_static;
  for (int k = 1; k * dt * rate <= 0.15 + 1e-12; ++k) {
    Tensor2 g;
    g[0][0] = g[1][1] = g[2][2] = -k * dt * rate / 3;
    RockRateLaw::State nr;
    RockLaw::State ns;
    s_rate = rate_law.stress(g, sr, nr, {k * dt, dt, 0});
    s_static = static_law.stress(g, ss, ns, {k * dt, dt, 0});
    sr = nr;
    ss = ns;
  }
  const double K = rate_law.lame.lambda + 2.0 / 3.0 * rate_law.lame.mu;
  EXPECT_NEAR(s_rate[2][2], -K * 0.15, 1e-6 * K);
  EXPECT_NEAR(s_static[2][2], -3 * K * (0.03 + 0.1 * 0.02), 1e-6 * K);
  EXPECT_EQ(rate_law.damage(sr), 0.0);
}

TEST(RockLaw, ShearBreaksDissipateWhatTheSpringsHeldAlsoWhenUpdatedInPlace) {
  // Simple shear gamma = 2 eps_xz to 3 % with u_s* = 0.01 mm at l = 1 mm (eps_s = 0.01): the
  // directions' shear springs break one group after another. The energy balance of the path,
  // int sigma : d eps (trapezoidal, 600 increments) = stored + dissipated, holds for the update
  // with a separate new state (as the material driver calls it) and for the update in place
  // (&old == &updated, as the time loop calls it). Tolerance: the trapezoidal rule misses at most
  // half an increment's work at each stress drop, and the drops add up to at most the peak stress:
  // 1/2 x 0.45 GPa x 5e-5 over the path's 7.2 MJ/m^3 = 1.6e-3 (measured +1.3e-4). Without the
  // in-place fix the shear springs' 6 % of the work went missing.
  sb::Body b = body("marble", "rock", "quasi_static");
  b.material.law_constants["lattice.us_star"] = 1e-5;
  LawContext ctx;
  ctx.lattice_reference_length = 1e-3;
  const auto law = RockLaw::from_body(b, ctx);
  const auto run = [&](bool in_place) {
    RockLaw::State st;
    double work = 0, prev_s = 0, peak = 0;
    const int n = 600;
    for (int k = 1; k <= n; ++k) {
      Tensor2 g;
      g[0][2] = 0.03 * k / n; // gamma = 0.03: eps_xz = 0.015
      Sym2 s;
      if (in_place) {
        s = law.stress(g, st, st, {});
      } else {
        RockLaw::State next;
        s = law.stress(g, st, next, {});
        st = next;
      }
      work += 0.5 * (s[0][2] + prev_s) * (0.03 / n); // sigma_xz d gamma = sigma : d eps
      prev_s = s[0][2];
      peak = std::max(peak, std::abs(s[0][2]));
    }
    Tensor2 g;
    g[0][2] = 0.03;
    const LawEnergy e = law.energy(g, st);
    EXPECT_GT(e.dissipated, 0.03 * work) << in_place; // the breaks did happen
    std::printf("[rock shear breaks, in place %d] work %.6g J/m^3, stored + dissipated %+.2e of "
                "it, dissipated %.3f of it, peak stress %.4g Pa\n",
                in_place, work, (e.stored + e.dissipated) / work - 1, e.dissipated / work, peak);
    EXPECT_NEAR(e.stored + e.dissipated, work, 2e-3 * work) << in_place;
    return e.dissipated;
  };
  EXPECT_NEAR(run(true), run(false), 1e-9 * run(false));
}

template <class F> std::string input_error(F&& f) {
  try {
    f();
  } catch (const sb::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(BadInput, LawsRefuseMissingParametersWithOneLine) {
  auto unknown = body("marble", "plastic", "quasi_static");
  EXPECT_NE(input_error([&] { ContinuumLaws::make(unknown, {}); }).find("unknown continuum_law"),
            std::string::npos);
  auto no_yield = body("pmma", "eos_j2", "dynamic");
  no_yield.material.strength.yield.reset(); // the shipped card has one
  EXPECT_NE(input_error([&] { ContinuumLaws::make(no_yield, {}); }).find("strength.yield"),
            std::string::npos);
  auto no_rate = body("copper", "rock_rate", "dynamic");
  EXPECT_NE(input_error([&] { ContinuumLaws::make(no_rate, {}); }).find("lattice.v_ref"),
            std::string::npos);
}

TEST(BadInput, SceneErrorsNameWhatIsWrong) {
  const auto overrides = testing::narrow_bar(1.0, 1.0);
  {
    auto scene = testing::confined_bar(overrides);
    scene.bodies.erase(scene.bodies.begin() + scene.body_index("marble2"));
    const auto msg = input_error([&] { testing::set_up(scene); });
    EXPECT_NE(msg.find("mesh body 'marble2' has no material"), std::string::npos) << msg;
  }
  {
    auto scene = testing::confined_bar(overrides);
    scene.gauges[0].plane.center[2] = 1.0; // 1 m downstream: no face of the mesh there
    const auto msg = input_error([&] { testing::set_up(scene); });
    EXPECT_NE(msg.find("gauge 'gauge1': no cell face"), std::string::npos) << msg;
  }
  {
    auto o = overrides;
    o.push_back("continuum.cfl=1.0");
    const auto msg = input_error([&] { testing::set_up(testing::confined_bar(o)); });
    EXPECT_NE(msg.find("above the stable limit"), std::string::npos) << msg;
    std::printf("%s\n", msg.c_str());
  }
}

// The default cfl runs at degree 1 and 2, and the largest cfl a refusal names is accepted.
// References: dt / (2/omega_max) is the ratio the setup computes from its own Lanczos estimate;
// at degree 2 the h/c estimate (node spacing h/2) is above 2/omega_max, so dt must be exactly
// cfl x 2/omega_max (to round-off); at degree 1 h/c is the smaller and dt stays below 0.9 of it.
TEST(TimeStep, DefaultCflIsStableAtBothDegreesAndTheSuggestedCflIsAccepted) {
  for (int degree : {1, 2}) {
    auto solver = testing::set_up(testing::confined_bar(testing::narrow_bar(6.0, 1.0, degree)));
    const double ratio = solver->dt() / solver->stable_dt();
    std::printf("degree %d, cfl 0.9: dt = %.4g ns = %.3f x 2/omega_max\n", degree,
                solver->dt() * 1e9, ratio);
    EXPECT_LE(ratio, 0.9 * (1 + 1e-12));
    if (degree == 2) {
      EXPECT_NEAR(ratio, 0.9, 1e-12);
    }
    auto o = testing::narrow_bar(6.0, 1.0, degree);
    o.push_back("continuum.cfl=1.0");
    const auto msg = input_error([&] { testing::set_up(testing::confined_bar(o)); });
    const auto at = msg.find("use continuum.cfl <= ");
    if (degree == 1 && at == std::string::npos) continue; // cfl 1 x h/c may be stable at degree 1
    ASSERT_NE(at, std::string::npos) << msg;
    const std::string suggested = msg.substr(at + 21);
    o.back() = "continuum.cfl=" + suggested;
    EXPECT_NO_THROW(testing::set_up(testing::confined_bar(o))) << "cfl " << suggested;
  }
}

TEST(Instability, AnOvercompressedFlyerStopsTheRunAndSaysWhere) {
  auto o = testing::narrow_bar(1.0, 1.0);
  o.push_back("bodies.flyer.continuum_law=\"eos_j2\"");
  o.push_back("impact.velocity=\"20 km/s\"");
  o.push_back("continuum.viscosity=false");
  const sb::Scene scene = testing::confined_bar(o);
  auto solver = testing::set_up(scene);
  try {
    testing::run(*solver, scene);
    ADD_FAILURE() << "expected a RunError";
  } catch (const sb::RunError& e) {
    const std::string msg = e.what();
    std::printf("%s\n", msg.c_str());
    EXPECT_NE(msg.find("unstable at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find(") m"), std::string::npos) << msg;
  }
}

// The continuum's law list (continuum/law_registry.hpp) and the case schema's choices for
// bodies.*.continuum_law name the same laws, and every pair of bodies.*.law names one of them.
TEST(LawRegistry, TheCaseSchemaOffersExactlyTheRegisteredContinuumLaws) {
  const sb::ParamDecl* d = sb::case_schema().match("bodies.flyer.continuum_law");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->choices, ContinuumLaws::names());
  for (const auto& pair : sb::law_pairs()) {
    const auto names = ContinuumLaws::names();
    EXPECT_NE(std::find(names.begin(), names.end(), pair.continuum), names.end()) << pair.law;
  }
}

} // namespace
} // namespace sb::continuum
