// Hostile input and stress runs (issue 16's table, one test per row): each asserts the behaviour
// a user should get — a refusal of one line with exit 2, a warning before the run, a run that
// keeps energy, a sweep that does not reuse a stale run, a clean interruption.
#include "cli_support.hpp"
#include "workbench/output/gauge_record.hpp"

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
const fs::path root = SB_SOURCE_DIR;
const fs::path exe = sb::test::shockbench_exe();
const std::string bar = (root / "cases/verification/confined_bar.toml").string();
const std::string headline = (root / "cases/zhao2021/lgg_385.toml").string();

using sb::test::Result;
using sb::test::shockbench;

using sb::test::read_json;

fs::path fresh_dir(const std::string& name) {
  return sb::test::fresh_dir("test-hostile", name);
}

// A private copy of the confined bar: its case, its .geo and the material cards, laid out as in
// the repository, so a test may edit a card.
fs::path private_bar(const fs::path& dir) {
  fs::create_directories(dir / "cases/verification");
  fs::create_directories(dir / "meshes");
  fs::copy(root / "cases/materials", dir / "cases/materials", fs::copy_options::recursive);
  fs::copy_file(root / "meshes/confined_bar.geo", dir / "meshes/confined_bar.geo");
  fs::copy_file(bar, dir / "cases/verification/bar.toml");
  return dir / "cases/verification/bar.toml";
}

void replace_in_file(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << file << " has no " << from;
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}
} // namespace

// Usage and file-system errors: exit 2 and one line naming what is wrong.
TEST(HostileInput, UsageAndFilesystemErrorsExitTwoWithOneLine) {
  const fs::path file = fresh_dir("cli") / "a_file";
  std::ofstream(file) << "x\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"run " + bar + " --method", "--method"},
      {"run " + bar + " --method lattice --threads 0 --out /tmp/sb_never",
       "expected a whole number"},
      {"run " + bar + " --method lattice --out " + file.string(), "is a file; expected a folder"},
      {"run " + bar + " --method lattice --out /proc/sb_never/x", "cannot create the folder"},
      {"frobnicate", "subcommand"},
  };
  for (const auto& [args, fragment] : bad) {
    const Result r = shockbench(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(fragment), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << args << "\n" << r.out;
  }
}

// Geometry: a flyer that overlaps or touches the specimen, a negative thickness, a particle size
// larger than a body are refused naming the key; a size that resolves a body by fewer than 3 is
// warned about.
TEST(HostileInput, ImpossibleGeometryIsRefusedAndThinBodiesWarned) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--set geometry.parameters.gap='-1 mm'", "key 'geometry.parameters.gap' = -1 mm"},
      {"--set geometry.parameters.gap='0 mm'", "key 'geometry.parameters.gap' = 0 mm"},
      {"--set geometry.parameters.marble1_thickness='-2 mm'",
       "key 'geometry.parameters.marble1_thickness' = -2 mm: expected a positive length"},
      {"--set lattice.particle_size='50 mm'", "key 'lattice.particle_size' = 50 mm: larger than"},
      {"--set continuum.mesh_size='8 mm'", "key 'continuum.mesh_size' = 8 mm: larger than"},
  };
  for (const auto& [set, fragment] : bad) {
    const Result r = shockbench("check " + bar + " " + set);
    EXPECT_EQ(r.code, 2) << set << "\n" << r.out;
    EXPECT_NE(r.out.find(fragment), std::string::npos) << set << "\n" << r.out;
    EXPECT_EQ(lines(r.out), 1) << r.out;
  }
  // d = 1.5 mm on the 2 mm marble layer: 1.3 particles across (fewer than 3).
  const Result r = shockbench("check " + bar + " --set lattice.particle_size='1.5 mm'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("warning: lattice.particle_size = 1.5 mm: body 'marble1' is 2 mm"),
            std::string::npos)
      << r.out;
}

// A card the lattice's shear cannot carry (nu 0.45) and a rate law's v_ref of 0 in a card: the
// first is warned about with the limit, the second refused by the card's own schema at `check`.
TEST(HostileInput, CardsAreCheckedBeforeAnyRun) {
  const fs::path dir = fresh_dir("cards");
  const fs::path c = private_bar(dir);
  replace_in_file(dir / "cases/materials/pmma.toml", "nu = 0.33", "nu = 0.45");
  Result r = shockbench("check " + c.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("has nu = 0.450, above 0.36"), std::string::npos) << r.out;

  replace_in_file(dir / "cases/materials/pmma.toml", "nu = 0.45", "nu = 0.33");
  replace_in_file(dir / "cases/materials/marble.toml", "v_ref = \"255 mm/s\"",
                  "v_ref = \"0 mm/s\"");
  r = shockbench("check " + c.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("lattice.v_ref"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
}

// The step estimate of `check` includes the contact's stiffness: a factor of 1e9 makes the
// contact step sqrt(1e9 / 2) smaller, and the estimate and a warning say so before any run.
TEST(HostileInput, CheckEstimatesStepsWithTheContactStiffness) {
  const Result r = shockbench("check " + bar + " --set lattice.contact_stiffness_factor=1e9");
  ASSERT_EQ(r.code, 0) << r.out;
  std::smatch m;
  const std::string out = r.out;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("about (\\d+) steps"))) << out;
  // The bonded step alone gives ~160 steps to 6 us; in contact the bound falls ~2e4-fold.
  EXPECT_GT(std::stol(m[1]), 1000000L) << out;
  EXPECT_NE(out.find("more than 1000000; expect a long run"), std::string::npos) << out;
}

// output.gauge_interval holds for the lattice too: 5 ns rows (interpolated between steps of
// ~28 ns), as the continuum writes them.
TEST(HostileInput, LatticeWritesRowsAtTheGaugeInterval) {
  const fs::path out = fresh_dir("cadence");
  const Result r = shockbench("run " + bar +
                              " --method lattice --quiet --set output.gauge_interval='5 ns'"
                              " --set time.end='1 us' --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const sb::GaugeRecord g = sb::read_gauge_csv(out / "lattice/gauges.csv");
  ASSERT_EQ(g.time.size(), 201u); // 0, 5, ..., 1000 ns
  for (size_t k = 0; k < g.time.size(); ++k)
    EXPECT_NEAR(g.time[k], 5e-9 * static_cast<double>(k), 1e-15);
}

// Elastic impacts keep energy: the penalty contact is conservative, so the balance error of the
// whole run stays within 1 % at 1500 and 2500 m/s (the bound; measured < 0.1 %).
TEST(HostileInput, ElasticImpactKeepsEnergyAtHighVelocity) {
  for (const char* v : {"1500 m/s", "2500 m/s"}) {
    const fs::path out = fresh_dir(std::string("energy-") + v[0]);
    const Result r = shockbench("run " + bar + " --method lattice --quiet --set impact.velocity='" +
                                v + "' --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const auto s = read_json(out / "summary.json")["methods"]["lattice"];
    EXPECT_LT(std::abs(s["energy"]["balance_error"].get<double>()), 0.01) << v;
  }
}

// A long run (200 us, ~7000 lattice steps, hundreds of reverberations in the stack): the exact
// reference traces at most its wavefront budget instead of stopping the run (it used to exit 3
// with "more than 20000000 wavefronts" after 1 GB), and still says where it holds: until the
// flyer separates, 5.23 us (hand check: the same as at time.end = 6 us).
TEST(HostileInput, LongRunsExactReferenceStaysWithinItsBudget) {
  const fs::path out = fresh_dir("long");
  const Result r = shockbench("analytic " + bar + " --set time.end='200 us' --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto e = read_json(out / "summary.json")["exact"];
  const Result six = shockbench("analytic " + bar + " --out " + (out / "six").string());
  ASSERT_EQ(six.code, 0) << six.out;
  const auto e6 = read_json(out / "six/summary.json")["exact"];
  EXPECT_DOUBLE_EQ(e["valid_until_s"].get<double>(), e6["valid_until_s"].get<double>());
  EXPECT_EQ(e["valid_until_reason"], "the flyer separates from the specimen");
}

// The paper's porosity (0.2, 0.3) runs to the end of the headline, on the 24 mm plate and on the
// full 74 mm one: the pores' mechanisms (particles with fewer than 4 bonds or a flat star), the
// particles that dominate an indefinite patch (PMMA's nu = 0.33 gives negative shear springs; on
// the full plate such a rim particle used to run away from 5 us on and stop the run at 8.0 us)
// and cut-off clusters are removed with them, and the porosity achieved is the one requested.
TEST(HostileInput, PaperPorosityRunsToTheEnd) {
  for (const char* diameter : {"24 mm", "74 mm"})
    for (const char* p : {"0.2", "0.3"}) {
      const fs::path out = fresh_dir(std::string("porosity-") + p + "-" + diameter);
      const Result r = shockbench("run " + headline +
                                  " --method lattice --quiet --threads 2 --set "
                                  "geometry.parameters.diameter='" +
                                  std::string(diameter) + "' --set lattice.porosity=" + p +
                                  " --out '" + out.string() + "'");
      ASSERT_EQ(r.code, 0) << diameter << " " << p << "\n" << r.out;
      const auto s = read_json(out / "summary.json")["methods"]["lattice"];
      EXPECT_NEAR(s["end_time_s"].get<double>(), 10e-6, 1e-7);
      // One particle of ~8500 eligible (24 mm) is 1.2e-4 of porosity: the drawn count is matched
      // exactly up to the last pass's residue.
      EXPECT_NEAR(s["porosity"]["achieved"].get<double>(), std::stod(p), 0.002) << s["porosity"];
      EXPECT_GT(s["porosity"]["mechanisms_removed"].get<long>(), 0) << s["porosity"];
      EXPECT_GT(s["porosity"]["indefinite_removed"].get<long>(), 0) << s["porosity"];
    }
}

// A sweep reuses a run only when nothing it read changed: editing the marble card's E makes the
// same point run again, with the new numbers.
TEST(HostileInput, SweepDoesNotReuseARunAfterACardEdit) {
  const fs::path dir = fresh_dir("reuse");
  const fs::path c = private_bar(dir);
  const std::string args = "sweep " + c.string() +
                           " --method lattice --vary impact.velocity=385 --set time.end='3 us' "
                           "--out " +
                           (dir / "out").string();
  Result r = shockbench(args);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto peak = [&] {
    return read_json(dir / "out/summary.json")["rows"][0]["gauge1.peak_Pa"].get<double>();
  };
  const double before = peak();
  r = shockbench(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("reused"), std::string::npos) << r.out; // nothing changed
  replace_in_file(dir / "cases/materials/marble.toml", "E = \"40.0 GPa\"", "E = \"80.0 GPa\"");
  r = shockbench(args);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("reused"), std::string::npos) << r.out;
  // A stiffer marble raises the impact stress (impedance match): more than 10 % here.
  EXPECT_GT(peak(), 1.1 * before);
}

// SIGINT: a run stops at the end of a step, keeps its gauges and writes summary.json with
// "interrupted": true, exit 130; a sweep forwards the signal and waits for its children.
TEST(HostileInput, InterruptionStopsCleanlyAndWritesTheSummary) {
  const auto start = [](const std::vector<std::string>& args, const fs::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
      FILE* f = std::freopen(log.c_str(), "w", stdout);
      if (f) dup2(fileno(stdout), fileno(stderr));
      std::vector<char*> argv;
      for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      _exit(127);
    }
    return pid;
  };
  const auto wait_for = [](pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const auto wait_file = [](const fs::path& f) {
    for (int i = 0; i < 600 && !fs::exists(f); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  };
  const fs::path out = fresh_dir("sigint-run");
  const pid_t run = start({exe.string(), "run", bar, "--method", "lattice", "--quiet", "--set",
                           "time.end=2000 us", "--out", out.string()},
                          out / "log");
  wait_file(out / "lattice/gauges.csv");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(run, SIGINT);
  EXPECT_EQ(wait_for(run), 130);
  const auto s = read_json(out / "summary.json");
  EXPECT_TRUE(s["interrupted"].get<bool>()) << s.dump();
  EXPECT_TRUE(s["methods"]["lattice"]["interrupted"].get<bool>());
  const sb::GaugeRecord g = sb::read_gauge_csv(out / "lattice/gauges.csv");
  EXPECT_GT(g.time.size(), 10u);
  EXPECT_LT(s["methods"]["lattice"]["end_time_s"].get<double>(), 2000e-6);

  const fs::path sw = fresh_dir("sigint-sweep");
  const pid_t sweep =
      start({exe.string(), "sweep", bar, "--method", "lattice", "--vary", "impact.velocity=300,400",
             "--jobs", "2", "--set", "time.end=2000 us", "--out", sw.string()},
            sw / "log");
  // Both children in their time loops (each has written gauge rows), so each has its handler
  // installed when the forwarded signal comes (a fixed delay raced a loaded machine).
  const auto children_running = [&] {
    int n = 0;
    if (fs::exists(sw / "runs"))
      for (const auto& e : fs::directory_iterator(sw / "runs"))
        n += fs::exists(e.path() / "lattice/gauges.csv");
    return n;
  };
  for (int i = 0; i < 1200 && children_running() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(children_running(), 2);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(sweep, SIGINT);
  EXPECT_EQ(wait_for(sweep), 130);
  // Every child stopped itself and wrote its summary before the sweep returned.
  int interrupted_children = 0;
  for (const auto& e : fs::directory_iterator(sw / "runs"))
    if (fs::exists(e.path() / "summary.json") &&
        read_json(e.path() / "summary.json").value("interrupted", false))
      ++interrupted_children;
  EXPECT_EQ(interrupted_children, 2);
}

// More threads than cores: clamped, said once, and the run goes on (it used to segfault).
TEST(HostileInput, ThreadCountIsClampedToTheCores) {
  const fs::path out = fresh_dir("threads");
  const Result r = shockbench("run " + bar +
                              " --method lattice --quiet --threads 100000 --set "
                              "time.end='1 us' --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("note: --threads 100000 is more than the"), std::string::npos) << r.out;
}

// The continuum's contact ties the two separately meshed impact faces at every mesh size of the
// reduced headline (it used to refuse h = 0.8 and 0.6 mm over 5e-10 m of gmsh round-off): each
// run has a constraint on every flyer front node and carries the impact.
TEST(HostileInput, ContinuumContactAtEveryMeshSize) {
  for (const char* h : {"2", "1.5", "1", "0.8", "0.6"}) {
    const fs::path out = fresh_dir(std::string("continuum-h") + h);
    const Result r = shockbench("run " + headline +
                                " --method continuum --quiet --set "
                                "geometry.parameters.diameter='24 mm' --set time.end='3.6 us' "
                                "--set lattice.particle_size='2 mm' --set continuum.mesh_size='" +
                                std::string(h) + " mm' --out " + out.string());
    ASSERT_EQ(r.code, 0) << h << "\n" << r.out;
    const auto s = read_json(out / "summary.json")["methods"]["continuum"];
    EXPECT_GT(s["contact_pairs"].get<long>(), 0) << h;
    EXPECT_EQ(s["contact_free_flyer_nodes"].get<long>(), 0) << h;
    // Gauge 1 (2 mm deep) has seen the wave by 3.6 us (contact at 3.0 us, ~0.5 us transit).
    EXPECT_GT(s["gauges"]["gauge1"]["peak_Pa"].get<double>(), 1e8) << h;
  }
}

// A flyer of 3/4 the specimen's diameter: its front nodes meet the specimen's face between the
// face's nodes (non-matching meshes), and the node-to-surface contact ties each to its point of
// the face. Reference: the same scene with the full-diameter flyer, whose meshes match node for
// node. Gauge 1 (radius 5 mm, 2 mm deep) lies inside the narrow flyer's footprint (radius 9 mm) and
// sees its peak 0.5 us after impact, before the release from the flyer's edge (4 mm away at
// ~4 km/s, ~1 us) arrives: the two peaks agree within 2 % (the meshes' difference; measured 0.7 %)
// and arrive within one step. Elastic bodies: the energy balance, contact losses and viscous work
// included, closes within 0.5 % (measured 0.12 %; round-off would be 1e-12, the rest is the
// viscosity's work on the discrete rates).
TEST(HostileInput, ContinuumContactWithANarrowerFlyer) {
  std::map<std::string, nlohmann::json> runs;
  for (const char* flyer : {"24", "18"}) {
    const fs::path out = fresh_dir(std::string("continuum-flyer") + flyer);
    const Result r = shockbench(
        "run " + headline +
        " --method continuum --quiet --set geometry.parameters.diameter='24 mm' --set "
        "geometry.parameters.flyer_diameter='" +
        std::string(flyer) +
        " mm' --set time.end='4 us' --set lattice.particle_size='2 mm' --set "
        "continuum.mesh_size='1.5 mm' --set bodies.flyer.continuum_law='\"elastic\"' --set "
        "bodies.marble1.continuum_law='\"elastic\"' --set "
        "bodies.marble2.continuum_law='\"elastic\"' --out " +
        out.string());
    ASSERT_EQ(r.code, 0) << flyer << "\n" << r.out;
    runs[flyer] = read_json(out / "summary.json")["methods"]["continuum"];
  }
  const auto& full = runs["24"];
  const auto& narrow = runs["18"];
  EXPECT_EQ(full["contact_max_target_nodes"].get<long>(), 1);   // matching: one node, weight 1
  EXPECT_GT(narrow["contact_max_target_nodes"].get<long>(), 1); // a point between face nodes
  EXPECT_EQ(narrow["contact_free_flyer_nodes"].get<long>(), 0);
  EXPECT_LT(narrow["contact_pairs"].get<long>(), full["contact_pairs"].get<long>());
  const double p_full = full["gauges"]["gauge1"]["peak_Pa"],
               p = narrow["gauges"]["gauge1"]["peak_Pa"];
  EXPECT_NEAR(p / p_full, 1.0, 0.02);
  EXPECT_NEAR(narrow["gauges"]["gauge1"]["arrival_s"].get<double>(),
              full["gauges"]["gauge1"]["arrival_s"].get<double>(), narrow["dt_s"].get<double>());
  for (const auto* s : {&full, &narrow})
    EXPECT_LT(std::abs((*s)["energy"]["balance_error"].get<double>()), 0.005);
}
