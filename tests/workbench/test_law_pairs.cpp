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
  // The copper flyer (hydro / eos_j2) and marble2 (hydro_rate / rock) are not counterparts.
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("bodies.flyer: lattice law 'hydro' and continuum law 'eos_j2' are not "
                      "counterparts (the lattice law's is 'rock')"),
            std::string::npos);
  EXPECT_NE(w[1].find("bodies.marble2"), std::string::npos);
  EXPECT_EQ(law_pair_description(s.body("marble1")), "hydro_rate / rock_rate (counterparts)");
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
