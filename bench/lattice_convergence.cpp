// Convergence of the lattice's ensemble mean on the wide confined bar
// (cases/verification/confined_bar_wide.toml, the README's lattice accuracy table) or another
// case with two gauges: for each
// particle size d, N lattice realizations (lattice.realization = 1 ... N) with the shipped
// defaults; per figure the ensemble mean's error against the exact elastic impedance match, its
// 95 % CI half-width and every run's error; then the observed order of the mean's |error| between
// successive sizes. Figures: the window plateau at both gauges (median over 15-80 % of the flyer's
// round trip after the 50 % arrival) and the wave speed between the gauges from the arrivals.
//
// usage: lattice_convergence [d_mm ...] [--case FILE] [--realizations N] [--threads N]
//                            [--set key=value ...]
//        (default d = 1 0.7 0.5 0.35 mm, N = 8, the wide bar; a run at 0.35 mm takes ~30 s on 2
//        threads; the second scene is cases/verification/confined_bar_alpmma.toml)
#include "lattice/lattice_run.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/analysis/run_summary.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/reference/scene_reference.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

struct Figure {
  const char* label;
  std::vector<double> errors; // per realization, relative to exact
  sb::EnsembleStat stat;
};

} // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes;
  std::vector<std::string> overrides;
  int threads = 2, realizations = 8;
  std::filesystem::path case_file =
      std::filesystem::path(SB_SOURCE_DIR) / "cases/verification/confined_bar_wide.toml";
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--case") && a + 1 < argc)
      case_file = argv[++a];
    else if (!std::strcmp(argv[a], "--set") && a + 1 < argc)
      overrides.push_back(argv[++a]);
    else if (!std::strcmp(argv[a], "--threads") && a + 1 < argc)
      threads = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--realizations") && a + 1 < argc)
      realizations = std::atoi(argv[++a]);
    else
      sizes.push_back(std::atof(argv[a]));
  }
  if (sizes.empty()) sizes = {1.0, 0.7, 0.5, 0.35};
  const auto out = std::filesystem::temp_directory_path() / "sb_lattice_convergence";
  std::printf("%s, %d realizations per size, ensemble mean error vs exact "
              "(+- 95 %% CI half-width)\n",
              case_file.filename().c_str(), realizations);
  std::printf("%6s %9s %20s %20s %20s %9s\n", "d_mm", "particles", "plateau gauge1",
              "plateau gauge2", "wave speed", "wall_s");
  std::vector<double> dvals;
  std::vector<std::vector<double>> means(3);
  for (double d : sizes) {
    Figure fig[3] = {{"gauge1", {}, {}}, {"gauge2", {}, {}}, {"speed", {}, {}}};
    double particles = 0, wall = 0;
    for (int r = 1; r <= realizations; ++r) {
      auto o = overrides;
      o.push_back("lattice.particle_size=" + std::to_string(d) + " mm");
      o.push_back("lattice.realization=" + std::to_string(r));
      const sb::Scene scene = sb::load_scene(case_file, o, sb::default_cache_dir());
      const sb::SceneReference ref = sb::scene_reference(scene, 1e-9);
      const nlohmann::json exact = sb::gauge_figures(scene, ref.record);
      sb::RunContext ctx;
      ctx.out_dir = out;
      ctx.cache_dir = sb::default_cache_dir();
      ctx.threads = threads;
      ctx.progress = false;
      const sb::MethodResult run = sb::lattice::run(scene, ctx);
      const nlohmann::json f = sb::gauge_figures(scene, run.gauges);
      for (int g = 0; g < 2; ++g) {
        const std::string name = run.gauges.names[g];
        fig[g].errors.push_back(f["gauges"][name]["plateau_window_Pa"].get<double>() /
                                    ref.gauges[g].plateau_stress -
                                1);
      }
      fig[2].errors.push_back(f["between_gauges"][0]["wave_speed_m_per_s"].get<double>() /
                                  ref.layers[1].longitudinal_speed -
                              1);
      particles += run.summary["particles"].get<double>() / realizations;
      wall += run.summary["wall_time_s"].get<double>();
    }
    std::printf("%6.3f %9.0f", d, particles);
    for (int k = 0; k < 3; ++k) {
      fig[k].stat = sb::ensemble_stat(fig[k].errors);
      std::printf(" %+10.2f%% +-%5.2f%%", 100 * fig[k].stat.mean, 100 * fig[k].stat.ci95);
      means[k].push_back(fig[k].stat.mean);
    }
    std::printf(" %9.1f\n", wall);
    for (int k = 0; k < 3; ++k) {
      std::printf("         %-7s runs:", fig[k].label);
      for (double e : fig[k].errors)
        std::printf(" %+.2f", 100 * e);
      std::printf(" %%\n");
    }
    dvals.push_back(d);
  }
  for (std::size_t i = 1; i < dvals.size(); ++i) {
    std::printf("observed order of |mean error|, d %.2f -> %.2f mm:", dvals[i - 1], dvals[i]);
    for (int k = 0; k < 3; ++k)
      std::printf(" %s %.2f",
                  k == 0   ? "gauge1"
                  : k == 1 ? "gauge2"
                           : "speed",
                  std::log(std::abs(means[k][i - 1]) / std::abs(means[k][i])) /
                      std::log(dvals[i - 1] / dvals[i]));
    std::printf("\n");
  }
  return 0;
}
