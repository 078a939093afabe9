// The continuum-to-lattice handoff against the full lattice on the same scene (by default the
// headline, cases/zhao2021/lgg_385_coupled.toml: the lattice in the flyer and marble1, 4 d of
// overlap, the continuum beyond): for each lattice realization r = 1 .. N, the full lattice
// (`--method lattice`) and the coupled run (`--method coupled`) on lattice r, as a user gets them
// (shipped defaults, the methods' own run functions); per gauge the coupled run's arrival, peak
// and plateau relative to the full lattice's, and the two runs' wall times. Each figure as the
// ensemble mean of the per-realization differences with its 95 % CI half-width, then every run.
//
// usage: coupled_vs_lattice [--case FILE] [--realizations N] [--threads N] [--set key=value ...]
//        (default N = 3, 2 threads: a realization of the headline is ~1 min for both runs;
//        the rate-dependent marble, both methods' laws: --set bodies.marble1.lattice_law=hydro_rate
//        --set bodies.marble2.lattice_law=hydro_rate --set bodies.marble1.continuum_law=rock_rate
//        --set bodies.marble2.continuum_law=rock_rate)
#include "coupling/coupled_run.hpp"
#include "lattice/lattice_run.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/analysis/run_summary.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/input/case_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

const char* const kFigures[] = {"arrival_s", "peak_Pa", "plateau_Pa"};

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> overrides;
  int threads = 2, realizations = 3;
  std::filesystem::path case_file =
      std::filesystem::path(SB_SOURCE_DIR) / "cases/zhao2021/lgg_385_coupled.toml";
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--case") && a + 1 < argc)
      case_file = argv[++a];
    else if (!std::strcmp(argv[a], "--set") && a + 1 < argc)
      overrides.push_back(argv[++a]);
    else if (!std::strcmp(argv[a], "--threads") && a + 1 < argc)
      threads = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--realizations") && a + 1 < argc)
      realizations = std::atoi(argv[++a]);
    else {
      std::fprintf(stderr, "coupled_vs_lattice: unknown argument '%s'\n", argv[a]);
      return 2;
    }
  }
  const auto out = std::filesystem::temp_directory_path() / "sb_coupled_vs_lattice";
  std::vector<std::string> gauges;
  // diff[g][f]: per realization, coupled / lattice - 1
  std::vector<std::vector<std::vector<double>>> diff;
  std::vector<double> wall_lattice, wall_coupled, ratio;
  for (int r = 1; r <= realizations; ++r) {
    auto o = overrides;
    o.push_back("lattice.realization=" + std::to_string(r));
    const sb::Scene scene = sb::load_scene(case_file, o, sb::default_cache_dir());
    // Both meshes into the cache first: a realization's first meshing (~14 s for the headline's
    // tetrahedra) is not the methods' cost.
    sb::generate_mesh(scene.geometry, scene.geometry_parameters, scene.lattice.particle_size,
                      sb::MeshKind::tetrahedral, sb::default_cache_dir(),
                      scene.lattice.realization);
    sb::generate_mesh(scene.geometry, scene.geometry_parameters, scene.continuum.mesh_size,
                      sb::MeshKind::hexahedral, sb::default_cache_dir());
    sb::RunContext ctx;
    ctx.cache_dir = sb::default_cache_dir();
    ctx.threads = threads;
    ctx.progress = false;
    ctx.out_dir = out / "lattice";
    const sb::MethodResult lattice = sb::lattice::run(scene, ctx);
    ctx.out_dir = out / "coupled";
    const sb::MethodResult coupled = sb::coupling::run(scene, ctx);
    const nlohmann::json fl = sb::gauge_figures(scene, lattice.gauges);
    const nlohmann::json fc = sb::gauge_figures(scene, coupled.gauges);
    if (gauges.empty()) {
      gauges = lattice.gauges.names;
      diff.assign(gauges.size(), std::vector<std::vector<double>>(3));
    }
    std::printf("realization %d figures (lattice / coupled):", r);
    for (std::size_t g = 0; g < gauges.size(); ++g)
      for (int f = 0; f < 3; ++f)
        std::printf(" %s %s %.4g / %.4g;", gauges[g].c_str(), kFigures[f],
                    fl["gauges"][gauges[g]][kFigures[f]].get<double>(),
                    fc["gauges"][gauges[g]][kFigures[f]].get<double>());
    std::printf("\n");
    for (std::size_t g = 0; g < gauges.size(); ++g)
      for (int f = 0; f < 3; ++f)
        diff[g][f].push_back(fc["gauges"][gauges[g]][kFigures[f]].get<double>() /
                                 fl["gauges"][gauges[g]][kFigures[f]].get<double>() -
                             1);
    wall_lattice.push_back(lattice.summary["wall_time_s"].get<double>());
    wall_coupled.push_back(coupled.summary["wall_time_s"].get<double>());
    ratio.push_back(wall_coupled.back() / wall_lattice.back());
    if (r == 1) {
      const auto& c = coupled.summary["coupling"];
      std::printf("%s: coupled = %zu lattice particles (of %zu), %zu continuum cells, %d ties; "
                  "%ld steps (lattice alone %ld)\n",
                  case_file.filename().c_str(),
                  coupled.summary["lattice"]["particles"].get<std::size_t>(),
                  lattice.summary["particles"].get<std::size_t>(),
                  coupled.summary["continuum"]["cells"].get<std::size_t>(), c["ties"].get<int>(),
                  coupled.summary["steps"].get<long>(), lattice.summary["steps"].get<long>());
    }
    const auto& split = coupled.summary["coupling"];
    std::printf(
        "realization %d: coupled setup %.1f s, loop %.1f s (lattice steps %.1f s, "
        "projection %.1f s, continuum steps %.1f s); lattice alone setup %.1f s, loop "
        "%.1f s\n",
        r, coupled.summary["setup_time_s"].get<double>(),
        coupled.summary["loop_time_s"].get<double>(), split["lattice_step_time_s"].get<double>(),
        split["projection_time_s"].get<double>(), split["continuum_step_time_s"].get<double>(),
        lattice.summary["setup_time_s"].get<double>(),
        lattice.summary["loop_time_s"].get<double>());
  }
  std::printf("coupled / full lattice - 1 over %d realizations: mean +- 95 %% CI half-width\n",
              realizations);
  std::printf("%-8s %-11s %18s   runs\n", "gauge", "figure", "mean");
  for (std::size_t g = 0; g < gauges.size(); ++g)
    for (int f = 0; f < 3; ++f) {
      const sb::EnsembleStat s = sb::ensemble_stat(diff[g][f]);
      std::printf("%-8s %-11s %+8.2f%% +-%5.2f%%  ", gauges[g].c_str(), kFigures[f], 100 * s.mean,
                  100 * s.ci95);
      for (double v : diff[g][f])
        std::printf(" %+.2f", 100 * v);
      std::printf(" %%\n");
    }
  const sb::EnsembleStat wr = sb::ensemble_stat(ratio);
  std::printf("wall time coupled / lattice: %.2f +- %.2f; runs (coupled s / lattice s):", wr.mean,
              wr.ci95);
  for (std::size_t r = 0; r < ratio.size(); ++r)
    std::printf(" %.1f/%.1f", wall_coupled[r], wall_lattice[r]);
  std::printf("\n");
  return 0;
}
