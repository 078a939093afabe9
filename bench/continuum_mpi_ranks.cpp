// The continuum on 1 or N MPI ranks (parallel::fullydistributed::Triangulation, METIS parts):
// wall time per rank count, and the check that N ranks write the same gauges as one.
//
//   mpirun -np N bench/continuum_mpi_ranks CASE OUT_DIR [key=value ...]
//       runs the case on N ranks and writes OUT_DIR/gauges.csv
//   bench/continuum_mpi_ranks --compare A/gauges.csv B/gauges.csv
//       prints the largest relative difference
//
// key=value pairs are case overrides (as --set). The comparison prints the largest |a - b| over
// all rows and gauges relative to the largest |a| of that gauge, and fails (exit 1) above 1e-9.
#include "continuum/continuum_run.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/output/gauge_record.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--compare") try {
      const auto a = sb::read_gauge_csv(argv[2]), b = sb::read_gauge_csv(argv[3]);
      if (a.time.size() != b.time.size() || a.names != b.names) {
        std::printf("different rows or gauges: %zu vs %zu rows\n", a.time.size(), b.time.size());
        return 1;
      }
      double worst = 0;
      for (std::size_t g = 0; g < a.names.size(); ++g) {
        double scale = 0, diff = 0;
        for (std::size_t k = 0; k < a.time.size(); ++k) {
          scale = std::max(scale, std::abs(a.stress[g][k]));
          diff = std::max(diff, std::abs(a.stress[g][k] - b.stress[g][k]));
        }
        std::printf("%s: max |a - b| = %.3e Pa, relative to max |a| = %.3e\n", a.names[g].c_str(),
                    diff, diff / scale);
        worst = std::max(worst, diff / scale);
      }
      std::printf("max relative difference %.3e (%s 1e-9)\n", worst, worst <= 1e-9 ? "<=" : ">");
      return worst <= 1e-9 ? 0 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: mpirun -np N %s CASE OUT_DIR [key=value ...]\n"
                 "       %s --compare A.csv B.csv\n",
                 argv[0], argv[0]);
    return 2;
  }
  sb::continuum::MpiScope mpi(argc, argv);
  try {
    std::vector<std::string> overrides(argv + 3, argv + argc);
    const sb::Scene scene = sb::load_scene(argv[1], overrides, sb::default_cache_dir());
    sb::RunContext ctx;
    ctx.out_dir = argv[2];
    ctx.cache_dir = sb::default_cache_dir();
    ctx.progress = false;
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = sb::continuum::run(scene, ctx);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sb::continuum::MpiScope::rank() == 0)
      std::printf("%d rank(s): %s cells, %s steps, wall %.2f s -> %s/gauges.csv\n",
                  sb::continuum::MpiScope::size(), result.summary["cells"].dump().c_str(),
                  result.summary["steps"].dump().c_str(), wall, argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
