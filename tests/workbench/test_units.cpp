// Units and dimensions: every case and card value goes through parse_quantity.
#include "workbench/input/units.hpp"

#include <gtest/gtest.h>

using namespace sb;

// Conversions are exact decimal scalings; 1e-12 relative covers binary rounding only.
TEST(Units, ParsesTheCardsUnits) {
  EXPECT_NEAR(parse_quantity("40 GPa").value, 40e9, 40e9 * 1e-12);
  EXPECT_EQ(parse_quantity("40 GPa").dimension, dim::stress);
  EXPECT_NEAR(parse_quantity("0.03 mm").value, 3e-5, 3e-5 * 1e-12);
  EXPECT_EQ(parse_quantity("0.03 mm").dimension, dim::length);
  EXPECT_NEAR(parse_quantity("385 m/s").value, 385.0, 1e-12);
  EXPECT_EQ(parse_quantity("385 m/s").dimension, dim::velocity);
  EXPECT_NEAR(parse_quantity("255 mm/s").value, 0.255, 1e-15);
  EXPECT_EQ(parse_quantity("255 mm/s").dimension, dim::velocity);
  EXPECT_NEAR(parse_quantity("2 us").value, 2e-6, 1e-18);
  EXPECT_EQ(parse_quantity("2 us").dimension, dim::time);
  EXPECT_NEAR(parse_quantity("2680 kg/m^3").value, 2680.0, 1e-9);
  EXPECT_EQ(parse_quantity("2680 kg/m^3").dimension, dim::density);
  // g/cm^3 = 1000 kg/m^3: a unit expression with two scaled factors.
  EXPECT_NEAR(parse_quantity("2.68 g/cm^3").value, 2680.0, 1e-9);
  EXPECT_NEAR(parse_quantity("3.94 km/s").value, 3940.0, 1e-9);
}

TEST(Units, BareNumberIsSI) {
  const auto q = parse_quantity("0.2");
  EXPECT_DOUBLE_EQ(q.value, 0.2);
  EXPECT_FALSE(q.had_unit);
  EXPECT_EQ(q.dimension, dim::none);
}

TEST(Units, RefusesUnknownUnitsAndGarbage) {
  EXPECT_THROW(parse_quantity("40 GPaa"), std::invalid_argument);
  EXPECT_THROW(parse_quantity("fast"), std::invalid_argument);
  EXPECT_THROW(parse_quantity(""), std::invalid_argument);
  EXPECT_THROW(parse_quantity("1 m^x"), std::invalid_argument);
  try {
    parse_quantity("385 furlongs");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown unit 'furlongs'"), std::string::npos);
  }
}

TEST(Units, FormatRoundTrips) {
  for (const auto& [v, d] : {std::pair{40e9, dim::stress}, std::pair{385.0, dim::velocity},
                             std::pair{2680.0, dim::density}, std::pair{1.155e-3, dim::length}}) {
    const auto q = parse_quantity(format_quantity(v, d));
    EXPECT_DOUBLE_EQ(q.value, v);
    EXPECT_EQ(q.dimension, d);
  }
}
