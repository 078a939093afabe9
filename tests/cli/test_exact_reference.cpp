// The right exact reference for every scene (elastic layers, the elastic-plastic shock match, or
// none), `check`'s law pairs, and the `material` command's output and refusals.
#include "cli_support.hpp"
#include "workbench/output/gauge_record.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
const fs::path root = SB_SOURCE_DIR;
using sb::test::Result;
using sb::test::shockbench;

using sb::test::read_json;

fs::path fresh_dir(const std::string& name) {
  return sb::test::fresh_dir("test-exact", name);
}

const std::string headline = (root / "cases/zhao2021/lgg_385.toml").string();
const std::string plastic = (root / "cases/verification/confined_bar_alpmma_plastic.toml").string();
} // namespace

TEST(ExactReference, RockDamageScenesSayTheyHaveNone) {
  const fs::path out = fresh_dir("none");
  const Result r = shockbench("analytic " + headline + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("no exact reference for this scene: marble1 (rock), marble2 (rock)"),
            std::string::npos)
      << r.out;
  const auto e = read_json(out / "summary.json")["exact"];
  EXPECT_EQ(e["kind"], "none");
  EXPECT_FALSE(e.contains("figures"));
  EXPECT_FALSE(fs::exists(out / "exact" / "gauges.csv"));
}

TEST(ExactReference, EosAndStrengthSceneIsComparedWithTheElasticPlasticMatch) {
  const fs::path out = fresh_dir("plastic");
  const Result r = shockbench("run " + plastic + " --method continuum --quiet --threads 2 --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto s = read_json(out / "summary.json");
  ASSERT_EQ(s["exact"]["kind"], "elastic_plastic_shock");
  for (const char* g : {"gauge1", "gauge2"}) {
    const double exact = s["exact"]["gauges"][g]["plateau_Pa"].get<double>();
    const double cont = s["methods"]["continuum"]["gauges"][g]["plateau_Pa"].get<double>();
    // The elastic match is 2.736 GPa; the elastic-plastic one 3.50 GPa (flyer and target
    // strength and Hugoniots). The target for the continuum: within 1 % (measured
    // -0.11 % and -0.10 % at h = 0.5 mm).
    EXPECT_GT(exact, 3.4e9) << g;
    EXPECT_NEAR(cont / exact, 1.0, 0.01) << g;
  }
  // The exact history is the plateau behind one shock in the PMMA (its plastic shock outruns
  // the 0.31 GPa precursor at 1000 m/s): zero before the arrival, the plateau after.
  const auto rec = sb::read_gauge_csv(out / "exact" / "gauges.csv");
  const auto& ep = s["exact"]["elastic_plastic_match"]["target"];
  EXPECT_FALSE(ep["two_waves"].get<bool>());
  const double arrival = s["exact"]["gauges"]["gauge2"]["arrival_s"].get<double>();
  const int g2 = rec.gauge_index("gauge2");
  const double plateau = ep["stress_Pa"].get<double>();
  for (std::size_t k = 0; k < rec.time.size(); ++k) // gauges.csv keeps 6 significant digits
    EXPECT_NEAR(rec.stress[g2][k], rec.time[k] < arrival ? 0.0 : plateau, 1e-5 * plateau);
}

TEST(ExactReference, CheckNamesEachBodysLawPair) {
  const Result r = shockbench("check " + headline);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("laws of marble1: hydro / rock (counterparts)"), std::string::npos);
  EXPECT_NE(r.out.find("warning: bodies.flyer: lattice law 'hydro' and continuum law 'eos_j2' "
                       "are not counterparts"),
            std::string::npos)
      << r.out;
}

TEST(MaterialCommand, WritesBothMethodsCurvesAndRefusesBadInputOnOneLine) {
  const fs::path out = fresh_dir("material");
  const Result r = shockbench("material " + headline +
                              " --body pmma --strain 0.002 --steps 10 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = read_json(out / "material.json");
  ASSERT_EQ(j["curves"].size(), 2u);
  // PMMA elastic (dynamic set E = 6.1 GPa, nu = 0.33): M = E (1 - nu) / ((1 + nu)(1 - 2 nu)),
  // the continuum's peak exactly; the lattice block within its accuracy on M (+3 % measured).
  const double M = 6.1e9 * 0.67 / (1.33 * 0.34);
  EXPECT_NEAR(j["curves"][0]["peak_path_stress_pa"].get<double>() / (M * 0.002), 1.0, 1e-9);
  EXPECT_NEAR(j["curves"][1]["peak_path_stress_pa"].get<double>() / (M * 0.002), 1.0, 0.06);
  EXPECT_TRUE(fs::exists(out / "material.csv"));
  EXPECT_TRUE(fs::exists(out / "material.svg"));

  for (const auto& [args, text] : std::vector<std::pair<std::string, std::string>>{
           {"--body nobody", "--body 'nobody': the case"},
           {"--body pmma --path twist", "--path 'twist': expected uniaxial_strain | hydrostatic"},
           {"--body pmma --strain -1", "--strain -1: expected a strain > 0"}}) {
    const Result bad = shockbench("material " + headline + " " + args + " --out " + out.string());
    EXPECT_EQ(bad.code, 2) << args;
    EXPECT_NE(bad.out.find(text), std::string::npos) << bad.out;
    EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << bad.out;
  }
}

// Each law pair's curves from one card (the equivalence the lattice - continuum differences rest
// on): marble's hydro springs against the continuum rock bundle, three lattice blocks, loading to
// 8 % uniaxial strain (beyond u_c1 and u_c2) and back. Measured: 2.0 - 3.3 % of the peak on
// uniaxial strain, 3.0 - 5.3 % on shear (4 blocks) (README "Material-point driver"); the blocks'
// own elastic error (+3 % on M at d = 1 mm) offsets part of the lattice's earlier yield (on a
// 24 d block with matched springs: 5.7 % and 3.3 %). 5 % is the bound asserted; the
// hydrostatic path (16 %: the relaxed lattice's bond strains spread by sd 0.34 around the affine
// one, bench/lattice_bond_strain_spread, which a bundle does not carry) is reported, not asserted.
TEST(MaterialCommand, HydroAndRockCurvesOfOneCardAgreeOnUniaxialStrainAndShear) {
  for (const char* path : {"uniaxial_strain", "shear"}) {
    const fs::path out = fresh_dir(std::string("pair_") + path);
    const Result r =
        shockbench("material " + headline + " --body marble1 --path " + path +
                   " --strain 0.08 --steps 40 --realizations 3 --threads 2 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const auto j = read_json(out / "material.json");
    EXPECT_EQ(j["curves"][0]["law"], "rock");
    EXPECT_EQ(j["curves"][1]["law"], "hydro");
    const double d = j["lattice_difference_from_continuum"]["mean"].get<double>();
    EXPECT_LT(d, 0.05) << path << "\n" << r.out;
    // Both damage: the path goes beyond the first yield.
    EXPECT_GT(j["curves"][0]["final_damage"].get<double>(), 0.0) << path;
    EXPECT_GT(j["curves"][1]["final_damage"].get<double>(), 0.0) << path;
  }
}

// `--block N`: the lattice block's side in particle sizes. With lattice.alpha = "matched" (k_n,
// k_s fitted on the 16 d cube of each realization) a 24 d block, a larger mesh than the one the
// factors were fitted on, measures marble's elastic M against the closed form M = E (1 - nu) /
// ((1 + nu)(1 - 2 nu)) that the continuum's curve is (asserted to 1e-9 above): measured 0.15 /
// 0.97 % for blocks r1 / r2 (README), within the carry-over of the factors to another mesh
// (tests/lattice/test_modulus_match.cpp: up to 1 % on M); 2 % asserted. A side below 6 d has no
// interior to speak of: refused on one line.
TEST(MaterialCommand, ALargerBlockWithMatchedSpringsPairsTheElasticLaws) {
  const fs::path out = fresh_dir("material_block");
  const Result r = shockbench("material " + headline +
                              " --body marble1 --strain 0.001 --steps 10 --realizations 2 "
                              "--block 24 --threads 2 --set 'bodies.marble1.law=\"elastic\"' "
                              "--set 'lattice.alpha=\"matched\"' --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = read_json(out / "material.json");
  EXPECT_EQ(j["block_cells"].get<double>(), 24.0);
  ASSERT_EQ(j["curves"].size(), 3u);
  for (int c = 1; c <= 2; ++c)
    EXPECT_LT(j["curves"][c]["difference_from_continuum"].get<double>(), 0.02) << r.out;
  const Result bad =
      shockbench("material " + headline + " --body marble1 --block 3 --out " + out.string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--block"), std::string::npos) << bad.out;
  EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << bad.out;
}

// The Hugoniot stiffening (lattice.hugoniot_stress) in both methods from one card key: marble to
// 12 % uniaxial strain, beyond the onset (7.0 %), where both curves should follow the card's
// Hugoniot, sigma_H(0.12) = 2680 kg/m^3 (2620 m/s)^2 0.12 / (1 - 3.319 x 0.12)^2 = 6.097 GPa
// (hand computed). Measured: continuum -0.03 % (the Hugoniot's excess as a pressure, exact on this
// path but for the 21-direction bundle's own tri-linear part: up to -1.4 % near the crossing at
// 7 %; 3 %, the bound for a pair), lattice +1.7 % / +3.8 % (blocks r1, r2; the block's own
// elastic error is +3 % on M at d = 1 mm): 5 %, the bound the other pair tests use for a lattice
// block. The blocks must reach equilibrium (no warning).
TEST(MaterialCommand, HugoniotStiffeningMakesBothMethodsFollowTheCardsHugoniot) {
  const fs::path out = fresh_dir("hugoniot");
  const Result r = shockbench("material " + headline +
                              " --body marble1 --set bodies.marble1.lattice.hugoniot_stress=\"12 "
                              "GPa\" --strain 0.12 --steps 24 --realizations 2 --threads 2 --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = read_json(out / "material.json");
  const double sH = 2680.0 * 2620.0 * 2620.0 * 0.12 / std::pow(1.0 - 3.319 * 0.12, 2);
  EXPECT_NEAR(sH, 6.097e9, 1e6);
  EXPECT_NEAR(j["curves"][0]["peak_path_stress_pa"].get<double>() / sH, 1.0, 0.03) << r.out;
  ASSERT_EQ(j["curves"].size(), 3u);
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"].dump();
  for (std::size_t b = 1; b < j["curves"].size(); ++b)
    EXPECT_NEAR(j["curves"][b]["peak_path_stress_pa"].get<double>() / sH, 1.0, 0.05) << r.out;
  // check names it with the body's law pair.
  const Result c =
      shockbench("check " + headline + " --set bodies.marble1.lattice.hugoniot_stress=\"12 GPa\"");
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_NE(c.out.find("laws of marble1: hydro / rock (counterparts), following the card's "
                       "Hugoniot to 12 GPa"),
            std::string::npos)
      << c.out;
  // A body whose laws do not read the key is told so (PMMA: elastic / brittle here).
  const Result p =
      shockbench("check " + headline + " --set bodies.pmma.lattice.hugoniot_stress=\"12 GPa\"");
  EXPECT_NE(p.out.find("warning: bodies.pmma: lattice.hugoniot_stress is read by the hydro, "
                       "hydro_rate, rock and rock_rate laws only"),
            std::string::npos)
      << p.out;
  // Without the key the seed's springs carry less than half of it (2.7 GPa, the plateau).
  const Result plain = shockbench("material " + headline +
                                  " --body marble1 --strain 0.12 --steps 24 --out " + out.string());
  ASSERT_EQ(plain.code, 0) << plain.out;
  EXPECT_LT(read_json(out / "material.json")["curves"][0]["peak_path_stress_pa"].get<double>(),
            0.5 * sH);
}

namespace {
// The headline with an elastic copper flyer and both marble layers following the card's
// Hugoniot (lattice.hugoniot_stress): the laws both methods carry have a closed-form shock match.
std::string hugoniot_scene(double v) {
  return headline + " --set bodies.flyer.law='\"elastic\"' --set " +
         "bodies.marble1.lattice.hugoniot_stress='\"12 GPa\"' --set " +
         "bodies.marble2.lattice.hugoniot_stress='\"12 GPa\"' --set " + "impact.velocity='\"" +
         std::to_string(int(v)) + " m/s\"'";
}
} // namespace

TEST(ExactReference, RockFollowingTheHugoniotIsComparedWithTheShockMatch) {
  const fs::path out = fresh_dir("hugoniot");
  const double v = 1000;
  const Result r = shockbench("analytic " + hugoniot_scene(v) + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto e = read_json(out / "summary.json")["exact"];
  ASSERT_EQ(e["kind"], "hugoniot_shock") << r.out;
  // Hand computation: the elastic flyer's stress Z (v - u), Z = rho c_L (copper card: 8930
  // kg/m^3, E 130.8 GPa, nu 0.31), against the marble card's rho0 (C0 + s u) u (2680 kg/m^3,
  // 2.62 km/s, 3.319): a quadratic in u. 10.2 GPa lies above the springs' own curve (the
  // crossing is 2.2 GPa) and the shock (5.1 km/s) outruns marble's elastic wave (4.07 km/s), so
  // one shock from rest is the exact state. The match bisects to 1e-15: 1e-9 is round-off.
  const double E = 130.8e9, nu = 0.31, rf = 8930.0;
  const double Z = rf * std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rf);
  const double rho0 = 2680.0, C0 = 2620.0, s = 3.319;
  const double b = rho0 * C0 + Z;
  const double u = (-b + std::sqrt(b * b + 4 * rho0 * s * Z * v)) / (2 * rho0 * s);
  const double sigma = rho0 * (C0 + s * u) * u;
  EXPECT_NEAR(sigma, 10.2e9, 0.01e9);
  EXPECT_NEAR(e["gauges"]["gauge1"]["plateau_Pa"].get<double>() / sigma, 1.0, 1e-9);
  EXPECT_NEAR(e["figures"]["gauges"]["gauge1"]["plateau_window_Pa"].get<double>() / sigma, 1.0,
              1e-9);
  // Gauge 2 sits at the marble - PMMA interface: its arrival is exact, its stress (the
  // transmitted one) is not traced, so the wave speed comes from the arrivals: U = C0 + s u.
  EXPECT_NEAR(e["figures"]["between_gauges"][0]["wave_speed_m_per_s"].get<double>() / (C0 + s * u),
              1.0, 1e-9);

  // Below 437 m/s of particle velocity the shock is slower than marble's elastic wave (the
  // springs' yield runs ahead as a ramp); above 12 GPa the springs no longer follow the card.
  const Result slow = shockbench("analytic " + hugoniot_scene(550) + " --out " + out.string());
  ASSERT_EQ(slow.code, 0) << slow.out;
  EXPECT_NE(slow.out.find("no exact reference for this scene: the shock the card's Hugoniot gives "
                          "marble1 (4.708 GPa) runs at 4057.1 m/s, below its elastic wave speed "
                          "4072.3 m/s"),
            std::string::npos)
      << slow.out;
  const Result fast = shockbench("analytic " + hugoniot_scene(1500) + " --out " + out.string());
  EXPECT_NE(fast.out.find("lies above lattice.hugoniot_stress = 12 GPa"), std::string::npos)
      << fast.out;
  // The rate form lifts the springs' curve with the rate: no closed form.
  const Result rate =
      shockbench("analytic " + hugoniot_scene(v) +
                 " --set bodies.marble1.law='\"hydro_rate\"' --out " + out.string());
  EXPECT_NE(rate.out.find("no exact reference for this scene: marble1 (rock_rate) carry rock "
                          "damage or rate laws"),
            std::string::npos)
      << rate.out;
}
