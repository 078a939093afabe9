// bodies.X.law: one key names both methods' laws; per-method keys override at the same level;
// the pairs that are counterparts and the warning for those that are not.
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/input/law_pairs.hpp"

#include <gtest/gtest.h>

namespace sb {
namespace {

const std::filesystem::path root = SB_SOURCE_DIR;

TEST(LawPairs, OneKeyChoosesBothLawsAndPerMethodKeysOverride) {
  // The headline case names lattice_law and continuum_law for the marble in the file; a --set of
  // law replaces both, a --set of a per-method key beside it overrides that side only.
  const Scene s = load_scene_without_geometry(
      root / "cases/zhao2021/lgg_385.toml",
      {"bodies.marble1.law=\"hydro_rate\"", "bodies.marble2.law=\"hydro_rate\"",
       "bodies.marble2.continuum_law=\"rock\"", "bodies.pmma.law=\"brittle\""});
  EXPECT_EQ(s.body("marble1").lattice_law, "hydro_rate");
  EXPECT_EQ(s.body("marble1").continuum_law, "rock_rate");
  EXPECT_EQ(s.body("marble2").lattice_law, "hydro_rate");
  EXPECT_EQ(s.body("marble2").continuum_law, "rock");
  EXPECT_EQ(s.body("pmma").continuum_law, "brittle");
  EXPECT_TRUE(laws_are_counterparts(s.body("marble1")));
  EXPECT_FALSE(laws_are_counterparts(s.body("marble2")));
  // The resolved case says where a derived law came from.
  EXPECT_NE(s.resolved_toml.find("bodies.marble1.continuum_law = \"rock_rate\""),
            std::string::npos);
  EXPECT_NE(s.resolved_toml.find("[from bodies.marble1.law]"), std::string::npos);

  const auto w = law_pair_warnings(s);
  // The copper flyer (hydro / eos_j2) and marble2 (hydro_rate / rock) are not counterparts; the
  // flyer's springs also cap it below the impact stress (tests/cli/test_cli.cpp, the figures).
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[2].find("bodies.flyer: the springs of lattice law 'hydro' go flat"),
            std::string::npos);
  EXPECT_NE(w[0].find("bodies.flyer: lattice law 'hydro' and continuum law 'eos_j2' are not "
                      "counterparts (the lattice law's is 'rock')"),
            std::string::npos);
  EXPECT_NE(w[1].find("bodies.marble2"), std::string::npos);
  EXPECT_EQ(law_pair_description(s.body("marble1")), "hydro_rate / rock_rate (counterparts)");
}

// continuum.bond_length is the continuum's own key: by default the lattice's mean bond length
// (1.28 x lattice.particle_size, the product exactly, written back as derived), and when a case
// pins it, a lattice at another particle size no longer moves the continuum's thresholds, and
// check says by how much the pair's strains then differ (hand value 1.28 x 0.64 mm / 1.28 mm =
// 0.640).
TEST(LawPairs, TheContinuumBondLengthIsItsOwnKeyAndCheckWarnsWhenThePairsDiffer) {
  const auto headline = root / "cases/zhao2021/lgg_385.toml";
  const std::vector<std::string> pair{"bodies.marble1.law=\"hydro_rate\"",
                                      "bodies.marble2.law=\"hydro_rate\""};
  const Scene s = load_scene_without_geometry(headline, pair);
  EXPECT_EQ(s.continuum.bond_length, kMeanBondLengthPerParticleSize * s.lattice.particle_size);
  EXPECT_NE(s.resolved_toml.find("[from lattice.particle_size]"), std::string::npos);
  for (const auto& w : law_pair_warnings(s))
    EXPECT_EQ(w.find("continuum.bond_length"), std::string::npos) << w;

  auto pinned = pair;
  pinned.push_back("continuum.bond_length=\"1.28 mm\"");
  pinned.push_back("lattice.particle_size=\"0.64 mm\"");
  const Scene p = load_scene_without_geometry(headline, pinned);
  EXPECT_DOUBLE_EQ(p.continuum.bond_length, 1.28e-3);
  std::size_t told = 0;
  for (const auto& w : law_pair_warnings(p))
    if (w.find("continuum.bond_length = 1.28 mm but the lattice's bonds are about 0.8192 mm") !=
        std::string::npos) {
      EXPECT_NE(w.find("0.640 x the lattice's yield and break strains"), std::string::npos) << w;
      ++told;
    }
  EXPECT_EQ(told, 2u); // marble1 and marble2 (hydro_rate / rock_rate with the card's raw uc1)

  // With lattice.thresholds = "strain" the lattice divides the same raw deformations by
  // continuum.bond_length too: the strains agree, and check says nothing.
  pinned.push_back("lattice.thresholds=\"strain\"");
  for (const auto& w : law_pair_warnings(load_scene_without_geometry(headline, pinned)))
    EXPECT_EQ(w.find("continuum.bond_length"), std::string::npos) << w;
}

TEST(LawPairs, AnUnknownPairNameIsOneLine) {
  try {
    load_scene_without_geometry(root / "cases/zhao2021/lgg_385.toml",
                                {"bodies.marble1.law=\"rock\""});
    FAIL() << "accepted law = rock";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies.marble1.law"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("\"hydro_rate\""), std::string::npos);
  }
}

} // namespace
} // namespace sb
