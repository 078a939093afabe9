// Material cards and case files: the shipped inputs parse to the paper's values, and bad input is
// refused with one line that names the file, the key, the value and what was expected.
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/input/material.hpp"
#include "workbench/input/parameters.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace sb;
namespace fs = std::filesystem;

namespace {
const fs::path root = SB_SOURCE_DIR;

// Expects `f` to throw InputError whose one-line message contains every fragment.
template <class F> void expect_input_error(F f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& frag : fragments)
      EXPECT_NE(msg.find(frag), std::string::npos) << "missing '" << frag << "' in: " << msg;
  }
}

// A scratch case folder with its own materials/ that tests can break.
struct ScratchCase {
  fs::path dir;
  ScratchCase() {
    dir = fs::temp_directory_path() /
          ("sb_case_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "cases" / "materials");
    fs::create_directories(dir / "cases" / "verification");
    for (const auto& e : fs::directory_iterator(root / "cases" / "materials"))
      fs::copy_file(e.path(), dir / "cases" / "materials" / e.path().filename());
    fs::create_directories(dir / "meshes");
    fs::copy_file(root / "meshes" / "confined_bar.geo", dir / "meshes" / "confined_bar.geo");
  }
  ~ScratchCase() { fs::remove_all(dir); }
  fs::path write_case(const std::string& text) const {
    const fs::path p = dir / "cases" / "verification" / "case.toml";
    std::ofstream(p) << text;
    return p;
  }
  fs::path write_card(const std::string& name, const std::string& text) const {
    const fs::path p = dir / "cases" / "materials" / (name + ".toml");
    std::ofstream(p) << text;
    return p;
  }
};

const char* minimal_case = R"(
[geometry]
file = "../../meshes/confined_bar.geo"
[bodies.flyer]
material = "copper"
[bodies.marble1]
material = "marble"
[impact]
velocity = "385 m/s"
[time]
end = "2 us"
)";
} // namespace

TEST(MaterialCards, ShippedCardsHoldTable1) {
  // Table 1 of the seed, exactly as printed.
  const auto marble = read_material_card(root / "cases/materials/marble.toml");
  EXPECT_DOUBLE_EQ(marble.density, 2680.0);
  EXPECT_DOUBLE_EQ(marble.elastic_set("quasi_static").E, 40e9);
  EXPECT_DOUBLE_EQ(marble.elastic_set("quasi_static").nu, 0.20);
  EXPECT_DOUBLE_EQ(marble.elastic_set("dynamic").E, 55.1e9);
  EXPECT_DOUBLE_EQ(marble.elastic_set("dynamic").nu, 0.31);
  EXPECT_DOUBLE_EQ(*marble.law_constant("lattice.uc1"), 0.03e-3);
  EXPECT_DOUBLE_EQ(*marble.law_constant("lattice.v_ref"), 0.255);
  const auto cu = read_material_card(root / "cases/materials/copper.toml");
  EXPECT_DOUBLE_EQ(cu.density, 8930.0);
  EXPECT_DOUBLE_EQ(cu.elastic_set("dynamic").E, 130.8e9);
  ASSERT_TRUE(cu.eos.has_value());
  EXPECT_DOUBLE_EQ(cu.eos->C0, 3940.0);
  EXPECT_DOUBLE_EQ(cu.eos->s, 1.49);
  const auto pmma = read_material_card(root / "cases/materials/pmma.toml");
  EXPECT_DOUBLE_EQ(pmma.density, 1187.0);
  EXPECT_DOUBLE_EQ(pmma.elastic_set("dynamic").nu, 0.33);
}

TEST(MaterialCards, WaveSpeedsMatchHandValues) {
  // DESIGN.md hand values, to the 1 m/s they are quoted with.
  EXPECT_NEAR(longitudinal_wave_speed({40e9, 0.20}, 2680), 4072, 0.5);
  EXPECT_NEAR(longitudinal_wave_speed({55.1e9, 0.31}, 2680), 5338, 0.5);
  EXPECT_NEAR(longitudinal_wave_speed({130.8e9, 0.31}, 8930), 4506, 0.5);
  EXPECT_NEAR(longitudinal_wave_speed({6.1e9, 0.33}, 1187), 2759, 0.5);
}

TEST(MaterialCards, BadCardsGiveOneClearLine) {
  ScratchCase sc;
  const auto neg = sc.write_card("bad", "name='x'\ndensity='-5 kg/m^3'\ndefault_elastic_set='a'\n"
                                        "[elastic.a]\nE='1 GPa'\nnu=0.2\n");
  expect_input_error([&] { read_material_card(neg); }, {"bad.toml", "density", "-5 kg/m^3", "> 0"});
  const auto nu = sc.write_card("bad", "name='x'\ndensity=1000\ndefault_elastic_set='a'\n"
                                       "[elastic.a]\nE='1 GPa'\nnu=0.5\n");
  expect_input_error([&] { read_material_card(nu); }, {"elastic.a.nu", "0.5", "< 0.5", "> -1"});
  const auto unit = sc.write_card("bad", "name='x'\ndensity='1000 m/s'\ndefault_elastic_set='a'\n"
                                         "[elastic.a]\nE='1 GPa'\nnu=0.2\n");
  expect_input_error([&] { read_material_card(unit); },
                     {"density", "1000 m/s", "expected density (kg/m^3)", "got velocity"});
  const auto missing = sc.write_card("bad", "name='x'\ndefault_elastic_set='a'\n"
                                            "[elastic.a]\nE='1 GPa'\nnu=0.2\n");
  expect_input_error([&] { read_material_card(missing); }, {"bad.toml", "missing key 'density'"});
  const auto typo = sc.write_card("bad", "name='x'\ndensty=1000\n");
  expect_input_error([&] { read_material_card(typo); },
                     {"unknown key 'densty'", "did you mean 'density'"});
}

TEST(CaseFiles, ShippedVerificationCaseResolves) {
  const Scene s = load_scene_without_geometry(root / "cases/verification/confined_bar.toml", {});
  EXPECT_DOUBLE_EQ(s.impact_velocity, 385.0);
  EXPECT_DOUBLE_EQ(s.end_time, 6e-6);
  ASSERT_EQ(s.bodies.size(), 4u);
  EXPECT_DOUBLE_EQ(s.body("marble1").elastic.E, 40e9);
  EXPECT_DOUBLE_EQ(s.body("flyer").initial_velocity[2], 385.0);
  ASSERT_EQ(s.gauges.size(), 2u);
  EXPECT_EQ(s.gauges[0].name, "gauge1");
  EXPECT_EQ(s.roller_surfaces, std::vector<std::string>{"lateral"});
  EXPECT_DOUBLE_EQ(s.geometry_parameters.at("width"), 6.0); // mm, the .geo's unit
  // The resolved scene names every key, defaults included, with units.
  EXPECT_NE(s.resolved_toml.find("impact.velocity = \"385 m/s\""), std::string::npos);
  EXPECT_NE(s.resolved_toml.find("lattice.shear = \"conservative\""), std::string::npos);
  EXPECT_NE(s.resolved_toml.find("bodies.pmma.lattice_law = \"elastic\""), std::string::npos);
}

TEST(CaseFiles, SetOverridesAnyKey) {
  const Scene s = load_scene_without_geometry(
      root / "cases/verification/confined_bar.toml",
      {"impact.velocity=550 m/s", "lattice.particle_size=0.5 mm",
       "bodies.marble1.elastic_set=dynamic", "bodies.marble1.lattice.uc1=\"0.003 mm\""});
  EXPECT_DOUBLE_EQ(s.impact_velocity, 550.0);
  EXPECT_DOUBLE_EQ(s.lattice.particle_size, 0.5e-3);
  EXPECT_DOUBLE_EQ(s.body("marble1").elastic.E, 55.1e9);
  EXPECT_DOUBLE_EQ(*s.body("marble1").material.law_constant("lattice.uc1"), 0.003e-3);
  EXPECT_DOUBLE_EQ(*s.body("marble2").material.law_constant("lattice.uc1"), 0.03e-3); // untouched
  // The resolved scene records the override as its source value.
  EXPECT_NE(s.resolved_toml.find("impact.velocity = \"550 m/s\""), std::string::npos);
}

TEST(CaseFiles, BadCasesGiveOneClearLine) {
  ScratchCase sc;
  const auto good = sc.write_case(minimal_case);
  EXPECT_NO_THROW(load_scene_without_geometry(good, {}));
  expect_input_error([&] { load_scene_without_geometry(good, {"impact.velocty=3"}); },
                     {"--set", "unknown key 'impact.velocty'", "did you mean 'impact.velocity'"});
  expect_input_error([&] { load_scene_without_geometry(good, {"impact.velocity=385 GPa"}); },
                     {"impact.velocity", "385 GPa", "expected velocity (m/s)", "got stress (Pa)"});
  expect_input_error(
      [&] { load_scene_without_geometry(good, {"bodies.flyer.material=unobtainium"}); },
      {"bodies.flyer.material", "unobtainium", "unknown material", "copper, marble, pmma"});
  expect_input_error([&] { load_scene_without_geometry(good, {"lattice.shear=lazy"}); },
                     {"lattice.shear", "lazy", "\"conservative\" \"paper\""});
  expect_input_error([&] { load_scene_without_geometry(good, {"geometry.file=nowhere.geo"}); },
                     {"geometry.file", "nowhere.geo", "not found"});
  expect_input_error(
      [&] { load_scene_without_geometry(good, {"bodies.marble1.elastic_set=wet"}); },
      {"bodies.marble1.elastic_set", "no elastic set 'wet'", "dynamic, quasi_static"});
  expect_input_error([&] { load_scene_without_geometry(good, {"output.gauge_interval=20 ns"}); },
                     {"output.gauge_interval", "<= 1"});
  std::string no_velocity = minimal_case;
  no_velocity.replace(no_velocity.find("velocity = \"385 m/s\""), 20, "flyer = \"flyer\"");
  const auto nv = sc.write_case(no_velocity);
  expect_input_error([&] { load_scene_without_geometry(nv, {}); },
                     {"case.toml", "missing key 'impact.velocity'", "velocity (m/s)"});
  const auto broken = sc.write_case("[impact\nvelocity = 3");
  expect_input_error([&] { load_scene_without_geometry(broken, {}); }, {"case.toml:1"});
}

TEST(Parameters, SuggestsNearestKeyWithTheUsersOwnNames) {
  Schema s;
  s.declare("bodies.*.material", ParamType::string, dim::none, "card");
  s.declare("impact.velocity", ParamType::number, dim::velocity, "v");
  EXPECT_EQ(s.nearest("bodies.anvil.materal"), "bodies.anvil.material");
  EXPECT_EQ(s.nearest("impact.speed"), "impact.velocity");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}
