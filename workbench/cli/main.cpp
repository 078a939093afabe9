// shockbench: one plate-impact scene, several methods, exact references.
//   shockbench check CASE        validate everything, print the scene
//   shockbench mesh CASE --method lattice|continuum --out FILE.vtu
//   shockbench analytic CASE --out DIR
//   shockbench run CASE --method lattice|continuum|all --out DIR
//   shockbench compare CASE --out DIR  exact + all methods, differences, report.html
//   shockbench sweep CASE --vary KEY=V1,V2 --out DIR [--jobs N]
//   shockbench keys              every case key with type, default and meaning
#include "workbench/case_file.hpp"
#include "workbench/case_schema.hpp"
#include "workbench/cli/commands.hpp"
#include "workbench/error.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>

namespace {
// Processes this one belongs to when started by an MPI launcher (Open MPI, MPICH/PMI), else 1.
long launcher_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(var)) return std::atol(v);
  return 1;
}
} // namespace

int main(int argc, char** argv) {
  using namespace sb;
  // Every shockbench process writes the whole output folder; N of them would race on the same
  // files. Distributed continuum runs go through bench/continuum_mpi_ranks.
  if (launcher_size() > 1) {
    std::fprintf(stderr,
                 "shockbench: error: started as %ld MPI processes; shockbench runs as one "
                 "process (for the continuum on N ranks: mpirun -np N "
                 "bench/continuum_mpi_ranks CASE OUT_DIR)\n",
                 launcher_size());
    return 2;
  }
  CLI::App app{"shockbench: plate-impact workbench (DLSM lattice, deal.II continuum, exact)"};
  app.require_subcommand(1);
  cli::Options o;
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
  run->add_option("--method", o.method, "lattice | continuum | all")->required();
  run->add_option("--out", o.out, "output folder")->required();
  run->add_option("--threads", o.threads, "threads for every method")->check(CLI::PositiveNumber);
  run->add_flag("--quiet", o.quiet, "no progress line");
  auto* compare = app.add_subcommand("compare", "exact + every method, differences, report.html");
  add_case(compare);
  compare->add_option("--out", o.out, "output folder")->required();
  compare->add_option("--threads", o.threads, "threads for every method")
      ->check(CLI::PositiveNumber);
  compare->add_flag("--quiet", o.quiet, "no progress line");
  std::vector<std::string> vary;
  int jobs = 1;
  auto* sweep = app.add_subcommand("sweep", "run a grid of scenes, one table, studies, report");
  add_case(sweep);
  sweep->add_option("--vary", vary,
                    "KEY=V1,V2,... (repeat for a grid; K1+K2=... links keys; default: the case's "
                    "sweep.vary)");
  sweep->add_option("--out", o.out, "output folder")->required();
  sweep->add_option("--method", o.method, "lattice | continuum | all")->default_val("all");
  sweep->add_option("--jobs", jobs, "runs at a time")->check(CLI::PositiveNumber);
  app.add_subcommand("keys", "list every case key");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (o.cache_dir.empty()) o.cache_dir = default_cache_dir();
  try {
    if (*check) return cli::check(o);
    if (*mesh) return cli::mesh(o);
    if (*analytic) return cli::analytic(o);
    if (*run) return cli::run(o);
    if (*compare) return cli::compare(o);
    if (*sweep) return cli::sweep(o, vary, jobs);
    std::fputs(case_schema().describe().c_str(), stdout);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "shockbench: error: %s\n", e.what());
    return 2;
  } catch (const RunError& e) {
    std::fprintf(stderr, "shockbench: run stopped: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shockbench: error: %s\n", e.what());
    return 1;
  }
}
