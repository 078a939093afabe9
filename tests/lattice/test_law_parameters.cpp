// Law parameters from a card (law_parameters.hpp): raw lattice parameters win, strengths map to
// u* = sigma d / E, a law that needs a parameter the card lacks is one clear InputError.
#include "lattice/law_parameters.hpp"
#include "workbench/base/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sb::lattice {
namespace {

Body marble() {
  Body b;
  b.name = "marble1";
  b.material.name = "marble";
  b.material.file = "marble.toml";
  b.elastic = {40e9, 0.2};
  return b;
}

TEST(LawParameters, StrengthsBecomeUltimateDeformations) {
  Body b = marble();
  b.material.strength.tensile = 8e6;
  b.material.strength.compressive = 120e6;
  const double d = 1e-3;
  const LawParameters p = resolve_law_parameters(b, "hydro", d);
  EXPECT_NEAR(p.un_star, 8e6 * d / 40e9, 1e-18); // 0.2 um
  EXPECT_NEAR(p.uc1, 120e6 * d / 40e9, 1e-18);   // 3 um: the seed's 0.003 mm <-> 120 MPa
  EXPECT_TRUE(std::isinf(p.us_star));            // no shear strength: never breaks in shear
  EXPECT_TRUE(std::isinf(p.uc2));
}

TEST(LawParameters, RawParametersWin) {
  Body b = marble();
  b.material.strength.compressive = 120e6;
  b.material.law_constants["lattice.uc1"] = 0.03e-3;
  b.material.law_constants["lattice.uc2"] = 0.1e-3;
  b.material.law_constants["lattice.beta_c1"] = 0.1;
  b.material.law_constants["lattice.v_ref"] = 0.255;
  b.material.law_constants["lattice.alpha"] = 0.43;
  const LawParameters p = resolve_law_parameters(b, "hydro_rate", 1e-3);
  EXPECT_EQ(p.uc1, 0.03e-3);
  EXPECT_EQ(p.uc2, 0.1e-3);
  EXPECT_EQ(p.beta_c1, 0.1);
  EXPECT_EQ(p.v_ref, 0.255);
  EXPECT_EQ(p.rate_alpha, 0.43);
}

TEST(LawParameters, MissingOrUnknownIsOneClearError) {
  Body b = marble();
  EXPECT_THROW(resolve_law_parameters(b, "hydro", 1e-3), InputError); // no uc1, no strength
  b.material.law_constants["lattice.uc1"] = 3e-6;
  EXPECT_THROW(resolve_law_parameters(b, "hydro_rate", 1e-3), InputError); // no v_ref
  EXPECT_THROW(resolve_law_parameters(b, "plastic", 1e-3), InputError);
  try {
    resolve_law_parameters(b, "hydro_rate", 1e-3);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("marble1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("v_ref"), std::string::npos);
  }
  // Elastic needs nothing.
  EXPECT_NO_THROW(resolve_law_parameters(marble(), "elastic", 1e-3));
}

} // namespace
} // namespace sb::lattice
