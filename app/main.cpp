// shockbench: one plate-impact scene, several methods, exact references.
//   shockbench check CASE        validate everything, print the scene
//   shockbench mesh CASE --method lattice|continuum --out FILE.vtu
//   shockbench analytic CASE --out DIR
//   shockbench run CASE --method lattice|continuum|all --out DIR
//   shockbench compare CASE --out DIR  exact + all methods, differences, report.html
//   shockbench sweep CASE --vary KEY=V1,V2 --out DIR [--jobs N]
//   shockbench stability CASE --out DIR [--full] [--jobs N]  the stability map of both methods
//   shockbench material CASE --body NAME --path P --strain X --rate R --out DIR  one body's laws
//   shockbench keys              every case key with type, default and meaning
#include "app/commands.hpp"
#include "app/launcher.hpp"
#include "app/methods.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/input/case_schema.hpp"
#include "workbench/run/interrupt.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fmt/format.h>
#include <thread>

int main(int argc, char** argv) {
  using namespace sb;
  CLI::App app{"shockbench: plate-impact workbench (DLSM lattice, deal.II continuum, exact)"};
  app.require_subcommand(1);
  cli::Options o;
  const CLI::Validator positive_count(
      [](std::string& v) {
        try {
          if (std::stol(v) >= 1 && v.find_first_not_of("0123456789") == std::string::npos)
            return std::string();
        } catch (const std::exception&) {
        }
        return "'" + v + "': expected a whole number >= 1";
      },
      "N >= 1");
  auto add_case = [&](CLI::App* sub) {
    sub->add_option("case", o.case_file, "case file (cases/**/*.toml)")->required();
    sub->add_option("--set", o.overrides,
                    "override any case key: --set impact.velocity=\"550 m/s\"");
    sub->add_option("--cache", o.cache_dir,
                    "mesh cache folder (default $SB_CACHE_DIR or ~/.cache)");
  };
  auto* check = app.add_subcommand("check", "validate a case and print its scene");
  add_case(check);
  auto* mesh = app.add_subcommand("mesh", "write the lattice or the continuum mesh as VTU");
  add_case(mesh);
  mesh->add_option("--method", o.method, "lattice | continuum")->required();
  mesh->add_option("--out", o.out, "output .vtu file")->required();
  auto* analytic = app.add_subcommand("analytic", "exact plateau stress and arrival at each gauge");
  add_case(analytic);
  analytic->add_option("--out", o.out, "output folder (exact/gauges.csv, summary.json)");
  auto* run = app.add_subcommand("run", "run the scene with one method or all");
  add_case(run);
  run->add_option("--method", o.method,
                  "lattice | continuum | coupled | all (coupled: a case with [coupling])")
      ->required();
  run->add_option("--out", o.out, "output folder")->required();
  run->add_option("--threads", o.threads, "threads for every method")->check(positive_count);
  run->add_flag("--quiet", o.quiet, "no progress line");
  const char* realizations_doc = "lattice realizations r0 ... r0+N-1 (r0 = lattice.realization): "
                                 "each run's results, their mean, sd and 95 % CI";
  run->add_option("--realizations", o.realizations, realizations_doc)->check(positive_count);
  auto* compare = app.add_subcommand("compare", "exact + every method, differences, report.html");
  add_case(compare);
  compare->add_option("--out", o.out, "output folder")->required();
  compare->add_option("--threads", o.threads, "threads for every method")->check(positive_count);
  compare->add_flag("--quiet", o.quiet, "no progress line");
  compare->add_option("--realizations", o.realizations, realizations_doc)->check(positive_count);
  std::vector<std::string> vary;
  int jobs = 1;
  auto* sweep = app.add_subcommand("sweep", "run a grid of scenes, one table, studies, report");
  add_case(sweep);
  sweep->add_option("--vary", vary,
                    "KEY=V1,V2,... (repeat for a grid; K1+K2=... links keys; default: the case's "
                    "sweep.vary)");
  sweep->add_option("--out", o.out, "output folder")->required();
  sweep->add_option("--method", o.method, "lattice | continuum | all")->default_val("all");
  sweep->add_option("--jobs", jobs, "runs at a time")->check(positive_count);
  sweep
      ->add_option("--realizations", o.realizations,
                   "lattice: each point an ensemble of N realizations (mean, sd, 95 % CI)")
      ->check(positive_count);
  bool full = false;
  auto* stability = app.add_subcommand(
      "stability", "run each method over a grid of settings; stability.csv, maps, report");
  add_case(stability);
  stability->add_option("--out", o.out, "output folder")->required();
  stability->add_flag("--full", full, "the whole grid (default: 2-3 values per axis)");
  stability->add_option("--jobs", jobs, "runs at a time")->check(positive_count);
  cli::MaterialOptions mat;
  auto* material = app.add_subcommand(
      "material", "drive one body's laws along a homogeneous strain path: material.csv, plot");
  add_case(material);
  material->add_option("--body", mat.body, "body of the case")->required();
  material->add_option("--path", mat.path, "uniaxial_strain | hydrostatic | shear")
      ->capture_default_str();
  material->add_option("--strain", mat.drive.peak_strain, "peak path strain (compression > 0)")
      ->capture_default_str();
  material->add_option("--rate", mat.drive.rate, "strain rate, 1/s")->capture_default_str();
  material->add_option("--steps", mat.drive.steps_per_leg, "increments per leg (load, unload)")
      ->capture_default_str()
      ->check(positive_count);
  material
      ->add_option("--block", mat.drive.block_cells,
                   "side of the lattice block in particle sizes: 10 (the relaxed calibration's "
                   "cube; its held surface and few cells leave M 3-6 % off the card) or more (24 "
                   "with lattice.alpha = \"matched\": within about 1 %, 10x the cost)")
      ->capture_default_str()
      ->check(CLI::Range(6.0, 40.0));
  material->add_option("--out", o.out, "output folder")->required();
  material->add_option("--threads", o.threads, "threads")->check(positive_count);
  material
      ->add_option("--realizations", o.realizations,
                   "lattice blocks of realizations r0 ... r0+N-1 (r0 = lattice.realization)")
      ->check(positive_count);
  app.add_subcommand("keys", "list every case key");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every usage error: one line, exit 2 (as bad case input).
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::fprintf(stderr, "shockbench: usage: %s (see shockbench %s--help)\n", what.c_str(),
                 app.get_subcommands().empty()
                     ? ""
                     : (app.get_subcommands().front()->get_name() + " ").c_str());
    return 2;
  }
  if (o.cache_dir.empty()) o.cache_dir = default_cache_dir();
  install_interrupt_handlers();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (o.threads > cores) {
    std::fprintf(stderr,
                 "shockbench: note: --threads %d is more than the %d cores here; using %d\n",
                 o.threads, cores, cores);
    o.threads = cores;
  }
  // Under mpirun only `run` shares the work (a distributed method on every rank, rank 0
  // writing); any other command would run N times into the same files.
  if (cli::launcher_size() > 1 && !*run) {
    if (cli::launcher_rank() == 0)
      std::fprintf(stderr,
                   "shockbench: error: started as %ld MPI processes; only 'run --method %s' runs "
                   "distributed\n",
                   cli::launcher_size(), cli::method_names(true).c_str());
    return 2;
  }
  try {
    if (!o.out.empty() && (*run || *compare || *sweep || *stability || *analytic || *material))
      cli::prepare_out_dir(o.out);
    if (*check) return cli::check(o);
    if (*mesh) return cli::mesh(o);
    if (*analytic) return cli::analytic(o);
    if (*run) return cli::run(o);
    if (*compare) return cli::compare(o);
    if (*sweep) return cli::sweep(o, vary, jobs);
    if (*stability) return cli::stability(o, full, jobs);
    if (*material) return cli::material(o, mat);
    std::fputs(case_schema().describe().c_str(), stdout);
    return 0;
  } catch (const InputError& e) {
    if (cli::launcher_rank() == 0) std::fprintf(stderr, "shockbench: error: %s\n", e.what());
    return 2;
  } catch (const Interrupted& e) {
    if (cli::launcher_rank() == 0) std::fprintf(stderr, "shockbench: interrupted: %s\n", e.what());
    return 128 + interrupt_signal();
  } catch (const RunError& e) {
    if (cli::launcher_rank() == 0) std::fprintf(stderr, "shockbench: run stopped: %s\n", e.what());
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    if (cli::launcher_rank() == 0)
      std::fprintf(stderr, "shockbench: error: %s: %s\n", e.path1().string().c_str(),
                   e.code().message().c_str());
    return 2;
  } catch (const std::exception& e) {
    if (cli::launcher_rank() == 0) std::fprintf(stderr, "shockbench: error: %s\n", e.what());
    return 1;
  }
}
