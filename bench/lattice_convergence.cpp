// Convergence of the lattice on the confined bar (cases/verification/confined_bar.toml): for
// each particle size d, the plateau at both gauges against the elastic impedance match, the wave
// speed between the gauges against c_L, and the relative L2 error of each gauge history against
// the exact layered solution; then the observed order of the history error in d.
//
// usage: lattice_convergence [d_mm ...] [--set key=value ...] [--threads N] [--alpha MODE]
//        (default d = 1 0.5 0.25 mm)
#include "lattice/lattice_run.hpp"
#include "workbench/case_file.hpp"
#include "workbench/history_error.hpp"
#include "workbench/run_summary.hpp"
#include "workbench/scene_reference.hpp"
#include "workbench/sweep_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<double> sizes;
  std::vector<std::string> overrides;
  int threads = 1;
  std::string alpha;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--set") && a + 1 < argc)
      overrides.push_back(argv[++a]);
    else if (!std::strcmp(argv[a], "--alpha") && a + 1 < argc)
      alpha = argv[++a];
    else if (!std::strcmp(argv[a], "--threads") && a + 1 < argc)
      threads = std::atoi(argv[++a]);
    else
      sizes.push_back(std::atof(argv[a]));
  }
  if (sizes.empty()) sizes = {1.0, 0.5, 0.25};
  const std::filesystem::path case_file =
      std::filesystem::path(SB_SOURCE_DIR) / "cases/verification/confined_bar.toml";
  const auto out = std::filesystem::temp_directory_path() / "sb_lattice_convergence";
  std::vector<double> err1, err2, dvals;
  std::printf("%8s %9s %8s %10s %10s %10s %10s %10s %9s\n", "d_mm", "particles", "steps",
              "plateau1", "plateau2", "speed", "L2_hist1", "L2_hist2", "wall_s");
  for (double d : sizes) {
    auto o = overrides;
    o.push_back("lattice.particle_size=" + std::to_string(d) + " mm");
    sb::Scene scene = sb::load_scene(case_file, o, sb::default_cache_dir());
    if (!alpha.empty()) scene.lattice.alpha_mode = alpha; // e.g. "relaxed" before the schema has it
    if (getenv("SB_EXTRA_GAUGE")) {
      sb::GaugeSpec g = scene.gauges[0];
      g.name = "extra";
      g.plane.center[2] = std::atof(getenv("SB_EXTRA_GAUGE")) * 1e-3;
      scene.gauges.push_back(g);
    }
    const sb::SceneReference ref = sb::scene_reference(scene, 1e-9);
    sb::RunContext ctx;
    ctx.out_dir = out;
    ctx.cache_dir = sb::default_cache_dir();
    ctx.threads = threads;
    ctx.progress = false;
    const sb::MethodResult r = sb::lattice::run(scene, ctx);
    const auto fig = sb::gauge_figures(scene, r.gauges);
    double plateau_err[2] = {0, 0}, hist_err[2] = {0, 0};
    for (int g = 0; g < 2; ++g) {
      const double exact = ref.gauges[g].plateau_stress;
      plateau_err[g] = fig["gauges"][r.gauges.names[g]]["plateau_Pa"].get<double>() / exact - 1;
      // History error over the span where the exact solution holds (ref.record ends there).
      hist_err[g] = sb::history_errors(ref.record, r.gauges).at(r.gauges.names[g]);
    }
    const double c_L = ref.layers[1].longitudinal_speed;
    const double speed = fig["between_gauges"][0]["wave_speed_m_per_s"].get<double>() / c_L - 1;
    std::printf("%8.3f %9ld %8ld %+9.2f%% %+9.2f%% %+9.2f%% %10.4f %10.4f %9.2f\n", d,
                r.summary["particles"].get<long>(), r.summary["steps"].get<long>(),
                100 * plateau_err[0], 100 * plateau_err[1], 100 * speed, hist_err[0], hist_err[1],
                r.summary["wall_time_s"].get<double>());
    std::printf("         setup %.2f s, loop %.2f s, %.3g bond-updates/s\n",
                r.summary["setup_time_s"].get<double>(), r.summary["loop_time_s"].get<double>(),
                r.summary["bond_updates_per_s"].get<double>());
    dvals.push_back(d);
    err1.push_back(hist_err[0]);
    err2.push_back(hist_err[1]);
  }
  if (dvals.size() >= 2) {
    const auto o1 = sb::convergence_order(dvals, err1), o2 = sb::convergence_order(dvals, err2);
    std::printf("observed order of the L2 history error in d: gauge1 %.2f, gauge2 %.2f\n", o1.slope,
                o2.slope);
  }
  return 0;
}
