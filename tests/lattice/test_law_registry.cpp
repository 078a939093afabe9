// The lattice's law list (lattice/law_registry.hpp) is the one place the laws are named: its
// registrar hands them to the input layer (workbench/input/law_catalog.hpp), so the case schema's
// choices for bodies.*.lattice_law, the pairs of bodies.*.law and the card's keys are the laws'
// own; this test checks that the registration reached them. And each law's stable-step
// contribution is its own.
#include "lattice/law_registry.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/input/law_pairs.hpp"
#include "workbench/input/material.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sb::lattice {
namespace {

TEST(LawRegistry, TheCaseSchemaOffersExactlyTheRegisteredLaws) {
  const ParamDecl* d = case_schema().match("bodies.flyer.lattice_law");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->choices, LatticeLaws::names());
  for (const auto& pair : law_pairs())
    EXPECT_TRUE(LatticeLaws::known(pair.lattice)) << "bodies.*.law = " << pair.law;
  // hydro_rate declares the rate keys: the card schema and the case's per-body override have them.
  EXPECT_NE(card_schema().match("lattice.v_ref"), nullptr);
  EXPECT_NE(case_schema().match("bodies.marble1.lattice.v_ref"), nullptr);
}

TEST(LawRegistry, EachLawGivesItsOwnStableStepContribution) {
  LawParameters p;
  p.beta_c1 = 0.2;
  p.beta_c2 = 1.0;
  EXPECT_EQ(make_bond_group("elastic", 0, 1, p)->tangent_ratio(), 1.0);
  EXPECT_EQ(make_bond_group("brittle", 0, 1, p)->tangent_ratio(), 1.0);
  EXPECT_EQ(make_bond_group("hydro", 0, 1, p)->tangent_ratio(), 1.0);
  p.beta_c2 = -1.5; // a softening branch steeper than k_n still bounds |K|: 1.5 k_n
  EXPECT_EQ(make_bond_group("hydro_rate", 0, 1, p)->tangent_ratio(), 1.5);
}

TEST(LawRegistry, AnUnknownLawNamesTheBodyAndTheRegisteredOnes) {
  Body b;
  b.name = "marble1";
  try {
    resolve_law_parameters(b, "plastic", 1e-3);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bodies.marble1.lattice_law = 'plastic': expected one of elastic, "
                           "brittle, hydro, hydro_rate");
  }
}

} // namespace
} // namespace sb::lattice
