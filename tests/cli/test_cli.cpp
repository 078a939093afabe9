// The shockbench executable: exit codes, the one-line error text, and the output contract of
// `analytic` (exact plateau and arrival against hand values).
#include "cli_support.hpp"
#include "workbench/output/gauge_record.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {
const fs::path root = SB_SOURCE_DIR;

using sb::test::Result;
using sb::test::shockbench;

const std::string bar = (root / "cases/verification/confined_bar.toml").string();

// The three figures after "M along x / y / z " that `check` prints for the body whose line starts
// at `from` (NaN when the label is missing).
std::array<double, 3> axis_moduli(const std::string& out, std::size_t from) {
  const std::string label = "M along x / y / z ";
  std::array<double, 3> m{NAN, NAN, NAN};
  const auto at = out.find(label, from);
  if (at == std::string::npos) return m;
  std::istringstream in(out.substr(at + label.size()));
  std::string slash;
  in >> m[0] >> slash >> m[1] >> slash >> m[2];
  return m;
}
} // namespace

TEST(Cli, CheckPassesOnEveryShippedCase) {
  for (const auto& e : fs::recursive_directory_iterator(root / "cases")) {
    if (e.path().extension() != ".toml" || e.path().parent_path().filename() == "materials")
      continue;
    const Result r = shockbench("check " + e.path().string());
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.out;
    EXPECT_NE(r.out.find("ok\n"), std::string::npos) << r.out;
  }
}

TEST(Cli, BadInputGivesOneLineAndNonZeroExit) {
  struct Bad {
    std::string args, fragment;
  };
  const std::vector<Bad> bad = {
      {"check " + bar + " --set impact.velocity='385 GPa'",
       "expected velocity (m/s), got stress (Pa)"},
      {"check " + bar + " --set impact.velocty=3", "did you mean 'impact.velocity'"},
      {"check " + bar + " --set gauges.gauge1.radius='9 mm'", "the gauge disk leaves the body"},
      {"check " + bar + " --set gauges.gauge1.surface=nowhere", "has no such physical surface"},
      {"check " + bar + " --set geometry.parameters.widht='5 mm'", "defines no such constant"},
      {"check /nonexistent/case.toml", "case file not found"},
      {"check " + bar + " --set 'lattice.porous_bodies=[\"granite\"]'",
       "key 'lattice.porous_bodies': \"granite\" is not a body of the case"},
      {"check " + bar + " --set lattice.alpha=affine", "lattice.alpha"},
      {"run " + bar + " --method magic --out /tmp/sb_never", "--method 'magic': expected"},
      {"check " + bar + " --set 'coupling.lattice_region.bodies=[\"granite\"]'",
       "key 'coupling.lattice_region.bodies': \"granite\" is not a body of the case"},
      {"check " + bar + " --set coupling.lattice_region.z_max='90 mm'",
       "key 'coupling.lattice_region.z_max': the interface plane z = 90 mm leaves one region "
       "empty"},
      {"check " + bar + " --set coupling.overlap=0", "coupling.overlap"},
      {"check " + (root / "cases/verification/confined_bar_coupled.toml").string() +
           " --set 'lattice.gauge_force=\"pair\"'",
       "key 'lattice.gauge_force' = \"pair\": a case with [coupling] weights the lattice's bonds"},
      {"check " + bar + " --set 'lattice.time_step=\"measured\"' --set lattice.dt_safety=0.97",
       "key 'lattice.dt_safety': 0.97 with lattice.time_step = \"measured\" leaves too little "
       "for what the Lanczos estimate of omega_max, which approaches it from below, may miss "
       "(expected a value <= 0.95"},
      {"check " + bar + " --set 'lattice.time_step=\"measured\"' --set 'lattice.shear=\"paper\"'",
       "key 'lattice.time_step': \"measured\" needs a symmetric stiffness, and lattice.shear = "
       "\"paper\" has none"},
      {"run " + bar + " --method coupled --out /tmp/sb_never",
       "--method coupled: the case " + bar + " has no [coupling] table"},
  };
  for (const auto& b : bad) {
    const Result r = shockbench(b.args);
    EXPECT_EQ(r.code, 2) << b.args << "\n" << r.out;
    EXPECT_NE(r.out.find(b.fragment), std::string::npos) << b.args << "\n" << r.out;
    // One line: the message and its newline, nothing else (no stack dump).
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

// A [coupling] table: the interface plane is the top of the listed bodies (marble1 is 0 .. 2 mm in
// plate_impact.geo), the overlap 4 d beyond it, and `check` counts both regions on the meshes
// the methods get (the lattice's particles are its tet mesh's nodes: the count check prints for
// the lattice above is the whole).
TEST(Cli, CheckPlansTheCoupledRegions) {
  const Result r = shockbench("check " + (root / "cases/zhao2021/lgg_385_coupled.toml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("coupling (bridging): lattice below z = 6.000 mm, continuum above z = "
                       "2.000 mm, overlap 2.000 .. 6.000 mm (4 x lattice.particle_size)"),
            std::string::npos)
      << r.out;
  const auto at = r.out.find("lattice region: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  unsigned long part = 0, whole = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "lattice region: %lu of %lu particles", &part, &whole),
            2);
  EXPECT_NE(r.out.find(std::to_string(whole) + " particles, "), std::string::npos)
      << "the plan's whole is the lattice's particle count\n"
      << r.out;
  EXPECT_GT(part, 0u);
  EXPECT_LT(part, whole);
}

// `check` builds the lattice the run would get and reports it: porosity only in the bodies the
// case names, and the elastic constants the lattice has beside the card's.
TEST(Cli, CheckReportsTheLatticeItWouldRun) {
  const Result r = shockbench("check " + bar +
                              " --set lattice.porosity=0.2 --set lattice.alpha=relaxed"
                              " --set 'lattice.porous_bodies=[\"marble1\", \"marble2\"]'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto at = r.out.find("porosity ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double achieved = std::stod(r.out.substr(at + 9));
  // Removal is by whole particles (about 300 marble particles at d = 1 mm) plus orphans: within
  // 0.01 of the request.
  EXPECT_NEAR(achieved, 0.2, 0.01) << r.out;
  EXPECT_NE(r.out.find("in [\"marble1\",\"marble2\"]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(relaxed alpha, conservative shear)"), std::string::npos) << r.out;
  // The flyer is not porous: its measured E stays within 2 % of the card (relaxed alpha).
  const auto flyer = r.out.find("    flyer ");
  ASSERT_NE(flyer, std::string::npos) << r.out;
  const auto pct = r.out.find("card 130.80, ", flyer);
  ASSERT_NE(pct, std::string::npos) << r.out;
  EXPECT_LT(std::abs(std::stod(r.out.substr(pct + 13))), 2.0) << r.out;
}

// The isotropic part of a body's affine stiffness (E, nu) can be the card's while the lattice is
// direction dependent: `check` prints the uniaxial-strain modulus M = C_aaaa along x, y and z.
// The headline's 6 mm marble plate (6 d thick at d = 1 mm, gmsh tets) is stiffer across its
// thickness, the direction the plate-impact wave runs: measured M_z minus the mean of M_x and M_y
// 11.9 / 12.5 / 11.7 points in realizations 1 / 2 / 3 (10.2 at d = 0.7 mm), with E within 0.3 %
// of the card.
// Asserted: the thickness direction above the plane by more than 5 points (half the measured
// gap), the two in-plane axes within 1.5 points of each other (measured 0.1-0.8 for this body: the
// plate is transversely isotropic), E within 2 % (the patch test's tolerance).
TEST(Cli, CheckShowsTheLatticeStiffnessAlongEachAxis) {
  const Result r = shockbench("check " + (root / "cases/zhao2021/lgg_385.toml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto marble = r.out.find("    marble2 ");
  ASSERT_NE(marble, std::string::npos) << r.out;
  const auto e = r.out.find("card 40.00, ", marble);
  ASSERT_NE(e, std::string::npos) << r.out;
  EXPECT_LT(std::abs(std::stod(r.out.substr(e + 12))), 2.0) << r.out;
  const auto [mx, my, mz] = axis_moduli(r.out, marble);
  EXPECT_GT(mz - 0.5 * (mx + my), 5.0) << r.out;
  EXPECT_LT(std::abs(mx - my), 1.5) << r.out;
  // A body too thin for interior particles says so instead of printing nothing.
  EXPECT_NE(r.out.find("marble1   hydro      no interior particles"), std::string::npos) << r.out;
}

// lattice.fabric = "axial" corrects that (fabric_correction.hpp): `check` prints each body's fit,
// and the interior's bond-virial moduli, measured through the run's kernels (not the fit's bond
// sums), then agree along z with the plane's mean (the same region and an affine strain: to the
// printed 0.01 %; as built 12 points apart, the test above). Marble1 has no interior and is
// fitted on every bond. An unknown value is refused with the choices.
TEST(Cli, AxialFabricMakesThePlatesThicknessModulusItsPlanes) {
  const std::string headline = (root / "cases/zhao2021/lgg_385.toml").string();
  const Result r = shockbench("check " + headline + " --set 'lattice.fabric=\"axial\"'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("marble1   lattice.fabric = \"axial\": springs x "), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("fitted on every bond"), std::string::npos) << r.out;
  const auto marble = r.out.find("    marble2   hydro ");
  ASSERT_NE(marble, std::string::npos) << r.out;
  const auto [mx, my, mz] = axis_moduli(r.out, marble);
  EXPECT_NEAR(mz, 0.5 * (mx + my), 0.02) << r.out;
  const Result bad = shockbench("check " + bar + " --set 'lattice.fabric=\"radial\"'");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("lattice.fabric"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("\"as_built\" \"axial\""), std::string::npos) << bad.out;
}

// lattice.alpha = "matched" (relaxed_calibration.hpp) scales each body's k_n and k_s by its own
// factor; `check` names them beside the affine constants it measures, and the two factors differ
// (one factor on E could not match M and G both: tests/lattice/test_modulus_match.cpp).
TEST(Cli, MatchedAlphaScalesBothSpringFamiliesAndCheckSaysBy) {
  const Result r = shockbench("check " + bar + " --set 'lattice.alpha=\"matched\"'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(matched alpha, conservative shear)"), std::string::npos) << r.out;
  const auto at = r.out.find("(affine: springs k_n x ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double kn = std::stod(r.out.substr(at + 23));
  const auto ks_at = r.out.find("k_s x ", at);
  ASSERT_NE(ks_at, std::string::npos) << r.out;
  const double ks = std::stod(r.out.substr(ks_at + 6));
  // Measured for the bar's bodies: k_n x 1.05-1.08, k_s x 0.82-1.22 (marble's above 1, the
  // negative shear springs of nu > 1/4 below); beyond (0.5, 2) the match refuses.
  EXPECT_GT(kn, 1.0) << r.out;
  EXPECT_LT(kn, 1.2) << r.out;
  EXPECT_GT(std::abs(ks / kn - 1), 0.1) << r.out;
  // The paper's pair-applied shear has no energy to match: refused in one line.
  const Result paper = shockbench(
      "check " + bar + " --set 'lattice.alpha=\"matched\"' --set 'lattice.shear=\"paper\"'");
  EXPECT_NE(paper.code, 0);
  EXPECT_NE(paper.out.find("key 'lattice.alpha': \"matched\" fits the energies of the "
                           "conservative shear springs"),
            std::string::npos)
      << paper.out;
}

// lattice.thresholds = "strain" scales every bond's deformation thresholds by l / l_ref with l_ref
// the continuum's bond length (continuum.bond_length, by default 1.28 d: 1.2800 mm for the bar's
// d = 1 mm, where the bar's lattice has its own mean bond length, 1.205 mm): `check` prints the
// length the laws were resolved with (summary.json's law_parameters.thresholds_at_length_m), and
// nothing without the key; a value that is not a choice is refused in one line naming the key and
// the choices.
TEST(Cli, StrainThresholdsAreNamedByCheckAndABadValueIsRefused) {
  const Result plain = shockbench("check " + bar);
  ASSERT_EQ(plain.code, 0) << plain.out;
  EXPECT_EQ(plain.out.find("deformation thresholds per bond"), std::string::npos) << plain.out;
  const Result r = shockbench("check " + bar + " --set 'lattice.thresholds=\"strain\"'");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string prefix = "deformation thresholds per bond: the card's u* x l / ";
  // The number after `label` in `out` (NaN when the label is missing: the EXPECT then fails).
  const auto after = [](const std::string& out, const std::string& label) {
    const auto at = out.find(label);
    return at == std::string::npos ? std::nan("") : std::stod(out.substr(at + label.size()));
  };
  EXPECT_NEAR(after(r.out, prefix), 1.28, 1e-4) << r.out;
  const Result pinned = shockbench("check " + bar + " --set 'lattice.thresholds=\"strain\"' " +
                                   "--set 'continuum.bond_length=\"1.5 mm\"'");
  ASSERT_EQ(pinned.code, 0) << pinned.out;
  EXPECT_NEAR(after(pinned.out, prefix), 1.5, 1e-4) << pinned.out;
  const Result bad = shockbench("check " + bar + " --set 'lattice.thresholds=\"length\"'");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.out.find("lattice.thresholds"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("\"displacement\""), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("\"strain\""), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("\"equalized\""), std::string::npos) << bad.out;
  // "equalized" refers to the same length and says what the setup measured: the bonds' ratios of
  // strain to applied strain in the relaxed hydrostatic state. A relaxation that did nothing would
  // leave every ratio 1 (sd 0, no iterations); the bar's measured sd is 0.22, mean 0.97 (the
  // calibration cube's interior bonds: sd 0.34, bench/lattice_bond_strain_spread; the held
  // surface bonds are 1 exactly). The all-elastic bar has no thresholds: nothing measured.
  const Result none = shockbench("check " + bar + " --set 'lattice.thresholds=\"equalized\"'");
  ASSERT_EQ(none.code, 0) << none.out;
  EXPECT_EQ(none.out.find("equalized: each bond"), std::string::npos) << none.out;
  const Result eq = shockbench("check " + bar + " --set 'lattice.thresholds=\"equalized\"' " +
                               "--set 'bodies.marble1.law=\"hydro\"'");
  ASSERT_EQ(eq.code, 0) << eq.out;
  EXPECT_NEAR(after(eq.out, prefix), 1.28, 1e-4) << eq.out;
  const std::string mean = "in a relaxed hydrostatic strain: mean ";
  EXPECT_NEAR(after(eq.out, mean), 1.0, 0.1) << eq.out;
  const auto m = eq.out.find(mean);
  ASSERT_NE(m, std::string::npos) << eq.out;
  EXPECT_GT(after(eq.out.substr(m), "sd "), 0.1) << eq.out;
  const auto cg = eq.out.find(" CG iterations", m);
  ASSERT_NE(cg, std::string::npos) << eq.out;
  EXPECT_GT(std::stoi(eq.out.substr(eq.out.rfind('(', cg) + 1)), 10) << eq.out;
}

// lattice.shear = "none" is a case value: the classic lattice of normal springs, whose Poisson
// ratio is 1/4 whatever the card says. `check` says so per body with the P-wave modulus offset
// (hand value for marble, E fixed: M(1/4) / M(0.2) = (0.75 / 0.625) / (0.8 / 0.72) = 1.08), and
// the lattice it builds measures nu = 0.25 and the card's E.
TEST(Cli, ShearNoneIsTheNormalSpringLatticeAndCheckSaysItsPoissonRatio) {
  const Result r = shockbench("check " + bar + " --set 'lattice.shear=\"none\"'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("bodies.marble2: lattice.shear = \"none\" gives the lattice nu = 0.25"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nu = 0.200); with the card's E its P-wave modulus is +8.0 % off"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(relaxed alpha, none shear)"), std::string::npos) << r.out;
  const auto flyer = r.out.find("    flyer ");
  ASSERT_NE(flyer, std::string::npos) << r.out;
  // The relaxed calibration fits M at nu = 1/4 on a 10 d cube; the scene's lattice measures its
  // E within 2 % of the card (as for the conservative lattice, test above), nu = 0.250.
  const auto pct = r.out.find("card 130.80, ", flyer);
  ASSERT_NE(pct, std::string::npos) << r.out;
  EXPECT_LT(std::abs(std::stod(r.out.substr(pct + 13))), 2.0) << r.out;
  EXPECT_NE(r.out.find("nu 0.250 (card 0.310)", flyer), std::string::npos) << r.out;

  const fs::path out = sb::test::fresh_dir("cli", "shear-none");
  // (gauge_force "pair" asked: without shear springs the gauge reads the spring force, and the
  // summary names the force it read.)
  const Result run = shockbench("run " + bar + " --method lattice --quiet --set " +
                                "'lattice.shear=\"none\"' --set 'lattice.gauge_force=\"pair\"' " +
                                "--out " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  const auto s = sb::test::read_json(out / "summary.json")["methods"]["lattice"];
  EXPECT_EQ(s["shear_form"], "none");
  EXPECT_EQ(s["gauge_setup"][0]["force"], "spring");
  // Every law elastic and no shear springs: an elastic impact keeps its energy (1 %, the
  // stability map's bound for the schemes).
  EXPECT_LT(std::abs(s["energy"]["balance_error"].get<double>()), 0.01);
}

// The seed's ideal elasto-plastic copper (hydro, u_c1 = 0.001 mm, beta 0) caps its springs, and so
// its uniaxial-strain stress, at A c1 / 3 (workbench/physics/hugoniot_stiffening.hpp) with
// A = 9 lambda + 6 mu = 1032.6 GPa (E 130.8 GPa, nu 0.31) and c1 = 0.001 mm / 1.28 mm (the
// lattice's mean bond length at d = 1 mm): 0.269 GPa, hand computed (a lattice block in
// `shockbench material --body flyer` levels off at 0.253 GPa). The impact's elastic match is
// 385 m/s x Z_Cu Z_m / (Z_Cu + Z_m) = 3.31 GPa (AnalyticMatchesHandValues). check says so, and
// stops saying so once the card's Hugoniot backs the springs.
TEST(Cli, CheckWarnsWhenAFlyersSpringsCapItBelowTheImpactStress) {
  const std::string headline = (root / "cases/zhao2021/lgg_385.toml").string();
  const Result r = shockbench("check " + headline);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: bodies.flyer: the springs of lattice law 'hydro' go flat at "
                       "their yield (beta_c2 = 0, no positive shear springs), so it carries at "
                       "most 0.269 GPa in uniaxial strain, below the impact's elastic match of "
                       "3.31 GPa"),
            std::string::npos)
      << r.out;
  // Marble's positive shear springs keep its curve rising: no warning for the target.
  EXPECT_EQ(r.out.find("warning: bodies.marble1: the springs"), std::string::npos) << r.out;
  const Result backed =
      shockbench("check " + headline + " --set 'bodies.flyer.lattice.hugoniot_stress=\"12 GPa\"'");
  ASSERT_EQ(backed.code, 0) << backed.out;
  EXPECT_EQ(backed.out.find("go flat at their yield"), std::string::npos) << backed.out;
}

// The impact face (workbench/run/model.hpp): each method's contact force over the flyer's face,
// written as impact_face.csv on the gauges' rows and reduced by the same gauge analysis.
TEST(Cli, RunRecordsTheImpactFaceAndTheContinuumMatchesTheHandValue) {
  const fs::path out = sb::test::fresh_dir("cli", "impact-face");
  const Result r = shockbench("run " + bar + " --method all --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("impact_face plateau_window_Pa"), std::string::npos) << r.out;
  const auto j = sb::test::read_json(out / "summary.json");
  // Exact: the elastic match at the face, sigma = v Z1 Z2 / (Z1 + Z2) = 3.30 GPa (hand values of
  // AnalyticMatchesHandValues, 3 figures), from the impact at gap / v = 0.5 mm / 385 m/s.
  const auto& exact = j["exact"]["figures"]["impact_face"];
  EXPECT_NEAR(exact["plateau_Pa"].get<double>(), 3.30e9, 0.01e9);
  EXPECT_NEAR(exact["arrival_s"].get<double>(), 0.5e-3 / 385.0, 1e-12);
  for (const char* method : {"lattice", "continuum"}) {
    const auto& f = j["methods"][method]["impact_face"];
    // The flyer's face is the bar's 6 mm x 6 mm section, flat: its triangles (lattice) and
    // quadrilaterals (continuum) sum to it, to the meshes' node coordinates (the hex mesh's are
    // 1.7e-8 off in relative terms: 1e-6).
    EXPECT_NEAR(f["area_m2"].get<double>(), 36e-6, 36e-6 * 1e-6) << method;
    const auto face = sb::read_gauge_csv(out / method / "impact_face.csv");
    const auto gauges = sb::read_gauge_csv(out / method / "gauges.csv");
    ASSERT_EQ(face.names, std::vector<std::string>{"impact_face"}) << method;
    EXPECT_EQ(face.time, gauges.time) << method;      // the same rows
    EXPECT_EQ(face.stress[0].front(), 0.0) << method; // the gap is open at t = 0
  }
  // The continuum's face (h = 0.5 mm, no viscosity) holds the match within 1 %, the tolerance of
  // its gauges' plateaus on this bar (tests/continuum/test_confined_bar.cpp).
  const auto& c = j["methods"]["continuum"]["impact_face"];
  EXPECT_NEAR(c["plateau_window_Pa"].get<double>(), 3.305e9, 0.033e9);
  EXPECT_NEAR(c["plateau_window_error"].get<double>(),
              c["plateau_window_Pa"].get<double>() / exact["plateau_Pa"].get<double>() - 1, 1e-12);
  // The lattice's face (one lattice, d = 1 mm, 6 particles across) lies within 10 % of the
  // match: realizations 1-8 of this bar give +2.9 ... +6.4 % (README "Impact face"; the lattice
  // is stiffer along z than the cards), and a sign, area or missing-half error would not.
  EXPECT_NEAR(j["methods"]["lattice"]["impact_face"]["plateau_window_Pa"].get<double>(), 3.305e9,
              0.33e9);
}

TEST(Cli, AnalyticMatchesHandValues) {
  const fs::path out = fs::temp_directory_path() / "sb_cli_analytic";
  fs::remove_all(out);
  const Result r = shockbench("analytic " + bar + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  // Hand values: Z_Cu = 8930 x 4506, Z_marble = 2680 x 4072, Z_PMMA = 1187 x 2759;
  // sigma = v Z1 Z2 / (Z1 + Z2) = 3.30 GPa; into PMMA x 2 Z_P / (Z_m + Z_P) = 1.53 GPa.
  // Tolerance: the hand values are quoted to 3 figures (3.3053 -> 3.30, 1.5260 -> 1.53 GPa).
  const auto& g = j["exact"]["gauges"];
  EXPECT_NEAR(g["gauge1"]["plateau_Pa"].get<double>(), 3.30e9, 0.01e9);
  EXPECT_NEAR(g["gauge2"]["plateau_Pa"].get<double>(), 1.53e9, 0.01e9);
  // Arrival = gap / v + z / c_L(marble) with gap 0.5 mm, z = 2 and 8 mm (to 1 ns, the hand
  // computation's rounding).
  const double t_imp = 0.5e-3 / 385.0;
  EXPECT_NEAR(j["exact"]["impact_time_s"].get<double>(), t_imp, 1e-12);
  EXPECT_NEAR(g["gauge1"]["arrival_s"].get<double>(), t_imp + 2e-3 / 4072.0, 1e-9);
  EXPECT_NEAR(g["gauge2"]["arrival_s"].get<double>(), t_imp + 8e-3 / 4072.0, 1e-9);
  // The CSV holds the same history on the lab clock: zero before arrival, the plateau after.
  const auto rec = sb::read_gauge_csv(out / "exact" / "gauges.csv");
  ASSERT_EQ(rec.names, (std::vector<std::string>{"gauge1", "gauge2"}));
  const auto& t = rec.time;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_imp + 2e-3 / 4072.0 - 1e-9) {
      EXPECT_EQ(rec.stress[0][k], 0.0);
    }
    if (t[k] > t_imp + 2e-3 / 4072.0 + 1e-9 &&
        t[k] < g["gauge1"]["plateau_until_s"].get<double>() - 1e-9) {
      EXPECT_NEAR(rec.stress[0][k], g["gauge1"]["plateau_Pa"].get<double>(), 1.0);
    }
  }
  // Rows at most 10 ns apart (the output contract).
  for (size_t k = 1; k < t.size(); ++k)
    ASSERT_LE(t[k] - t[k - 1], 10e-9 * (1 + 1e-9));
  EXPECT_TRUE(fs::exists(out / "scene.toml"));
  fs::remove_all(out);
}
