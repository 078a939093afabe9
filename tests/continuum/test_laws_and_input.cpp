// Constitutive laws against closed forms (Hugoniot of copper through one FE cell, the tri-linear
// hydro-compressive curve of the rock law and its rate form), and bad input / instability
// reporting (one clear line each).
#include "continuum/dof_nodes.hpp"
#include "continuum_test_support.hpp"
#include "workbench/error.hpp"
#include "workbench/material.hpp"

#include <gtest/gtest.h>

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

TEST(RockLaw, UniaxialStrainFollowsTheTriLinearCurveAndUnloadsDamaged) {
  // Marble card: u_c1 = 0.030 mm, u_c2 = 0.100 mm at d = 1 mm -> eps_c1 = 0.03, eps_c2 = 0.1;
  // beta_c1 = 0.1, beta_c2 = 0, lambda_dp = 1 (pure damage). M = E(1-nu)/((1+nu)(1-2nu)).
  const sb::Body b = body("marble", "rock", "quasi_static");
  LawContext ctx;
  ctx.lattice_reference_length = 1e-3;
  const auto law = RockLaw::from_body(b, ctx);
  const double E = b.elastic.E, nu = b.elastic.nu, M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  RockLaw::State st;
  auto load = [&](double kappa) {
    Tensor2 g;
    g[2][2] = -kappa;
    RockLaw::State next;
    const Sym2 s = law.stress(g, st, next, {});
    st = next;
    return s[2][2];
  };
  EXPECT_NEAR(load(0.02), -M * 0.02, 1e-9 * M);                             // elastic
  EXPECT_NEAR(load(0.05), -M * (0.03 + 0.1 * 0.02), 1e-9 * M);              // first branch
  EXPECT_NEAR(load(0.15), -M * (0.03 + 0.1 * 0.07 + 0.0 * 0.05), 1e-9 * M); // second branch
  const double damage = 1 - (0.03 + 0.1 * 0.07) / 0.15;
  EXPECT_NEAR(law.damage(st), damage, 1e-12);
  EXPECT_NEAR(load(0.05), -(1 - damage) * M * 0.05, 1e-9 * M); // unloading: secant, no healing
  EXPECT_NEAR(load(0.15), -(1 - damage) * M * 0.15, 1e-9 * M); // reloading to the old maximum
}

TEST(RockLaw, RateFormRaisesTheThresholdsByAlphaRateOverReference) {
  // Rate 1e3 /s against rate_ref = v_ref / d = 255 /s with alpha = 0.43: thresholds x 1.686, so
  // at kappa = 0.05 (beyond the static eps_c1 = 0.03) the point is still elastic.
  const sb::Body b = body("marble", "rock_rate", "quasi_static");
  const auto rate_law = RockRateLaw::from_body(b, {});
  const auto static_law = RockLaw::from_body(b, {});
  const double rate = 1e3, dt = 1e-9;
  RockRateLaw::State sr;
  RockLaw::State ss;
  Sym2 s_rate, s_static;
  for (int k = 1; k * dt * rate <= 0.05 + 1e-12; ++k) {
    Tensor2 g;
    g[2][2] = -k * dt * rate;
    RockRateLaw::State nr;
    RockLaw::State ns;
    s_rate = rate_law.stress(g, sr, nr, {k * dt, dt, 0});
    s_static = static_law.stress(g, ss, ns, {k * dt, dt, 0});
    sr = nr;
    ss = ns;
  }
  const double M = rate_law.lame.constrained();
  EXPECT_NEAR(s_rate[2][2], -M * 0.05, 1e-6 * M);
  EXPECT_NEAR(s_static[2][2], -M * (0.03 + 0.1 * 0.02), 1e-6 * M);
  EXPECT_EQ(rate_law.damage(sr), 0.0);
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
  auto solver = testing::set_up(testing::confined_bar(o));
  try {
    solver->run();
    ADD_FAILURE() << "expected a RunError";
  } catch (const sb::RunError& e) {
    const std::string msg = e.what();
    std::printf("%s\n", msg.c_str());
    EXPECT_NE(msg.find("unstable at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find(") m"), std::string::npos) << msg;
  }
}

} // namespace
} // namespace sb::continuum
