// `shockbench stability CASE --out DIR [--full] [--jobs N]`: the stability map. Every cell of
// every map (workbench/analysis/stability_map.hpp) is one `shockbench run` child, reused when
// nothing it depends on changed; a run that stops or is refused is a result here, not an error.
#include "app/commands.hpp"
#include "app/sweep_runner.hpp"
#include "workbench/analysis/stability_map.hpp"
#include "workbench/base/error.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/output/atomic_file.hpp"
#include "workbench/reference/scene_reference.hpp"

#include <fmt/format.h>

namespace sb::cli {
namespace fs = std::filesystem;
namespace {

// A run's file, or "" where the run did not get to write it (refused before it started).
std::string text_of(const fs::path& p) {
  return fs::exists(p) ? read_file_text(p, "run output") : "";
}

// Impedances rho c_L of the layer stack along z, flyer first (the exact reference's layers).
std::vector<double> stack_impedances(const Scene& scene) {
  std::vector<double> z;
  for (const auto& layer : scene_reference(scene, scene.output.gauge_interval).layers)
    z.push_back(layer.density * layer.longitudinal_speed);
  return z;
}

} // namespace

int stability(const Options& o, bool full, int parallel) {
  const Scene defaults = load_scene(o.case_file, o.overrides, o.cache_dir);
  const std::vector<double> impedances = stack_impedances(defaults);
  const std::vector<StabilityMap> maps = stability_maps(defaults, full);

  // One row per cell of every map; one job per distinct run (the case's own settings are a cell
  // of several maps and run once).
  std::vector<SweepJob> jobs;
  std::vector<nlohmann::json> rows;
  std::vector<long> job_of_row;
  std::map<std::string, std::string> defaults_dir;
  for (const auto& m : {std::string("lattice"), std::string("continuum")})
    defaults_dir[m] = (o.out / "runs" / (m + "-" + reuse_key(defaults, m, 1))).string();
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const auto& map = maps[k];
    for (const auto& y : map.y.values)
      for (const auto& x : map.x.values) {
        SweepJob job;
        job.point = {{map.x.key, x}, {map.y.key, y}};
        job.overrides = o.overrides;
        job.method = map.method;
        for (const auto& [key, value] : job.point)
          for (const auto& linked : linked_keys(key))
            job.overrides.push_back(linked + "=" + value);
        nlohmann::json row = {{"map", k},           {"method", map.method},
                              {"x_key", map.x.key}, {"x", x},
                              {"y_key", map.y.key}, {"y", y},
                              {"run", nullptr},     {"why", ""}};
        try {
          const Scene s = load_scene_without_geometry(o.case_file, job.overrides);
          job.dir = o.out / "runs" / (map.method + "-" + reuse_key(s, map.method, 1));
          row["speed_bound_m_s"] = elastic_speed_bound(impedances, s.impact_velocity);
        } catch (const InputError& e) { // refused by the case schema: no run to make
          row.update({{"outcome", "refused"}, {"exit_code", 2}, {"why", e.what()}});
          rows.push_back(row);
          job_of_row.push_back(-1);
          continue;
        }
        row["run"] = job.dir.filename().string();
        row["defaults"] = job.dir.string() == defaults_dir[map.method];
        long index = -1;
        for (std::size_t j = 0; j < jobs.size(); ++j)
          if (jobs[j].dir == job.dir) index = static_cast<long>(j);
        if (index < 0) {
          index = static_cast<long>(jobs.size());
          jobs.push_back(job);
        }
        rows.push_back(row);
        job_of_row.push_back(index);
      }
  }
  fmt::print(stderr, "[stability] {} maps, {} cells, {} runs, {} at a time\n", maps.size(),
             rows.size(), jobs.size(), parallel);
  const auto results = run_sweep_jobs(jobs, o.case_file, o.cache_dir, parallel, true);

  std::size_t failed = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& row = rows[i];
    if (job_of_row[i] >= 0) {
      const SweepJob& job = jobs[job_of_row[i]];
      const nlohmann::json& m = results[job_of_row[i]];
      const StabilityOutcome c = classify_run(
          m["exit_code"].get<int>(), text_of(job.dir / "run.log"), m,
          text_of(job.dir / job.method / "gauges.csv"), row["speed_bound_m_s"].get<double>());
      row.update({{"outcome", c.outcome},
                  {"exit_code", c.exit_code},
                  {"balance_error", c.balance_error},
                  {"max_speed_m_s", c.max_speed},
                  {"finite", c.finite},
                  {"stop_step", c.stop_step},
                  {"stop_time_s", c.stop_time_s},
                  {"stop_body", c.stop_body},
                  {"stop_particle", c.stop_particle},
                  {"why", c.why}});
      if (m.contains("wall_time_s")) row["wall_time_s"] = m["wall_time_s"];
    }
    if (row["outcome"] == "failed") ++failed;
  }

  write_file_atomically(o.out / "stability.csv", stability_csv(rows));
  nlohmann::json summary = {{"case", o.case_file.string()},
                            {"grid", full ? "full" : "small"},
                            {"impedances_Pa_s_per_m", impedances},
                            {"rows", rows}};
  write_file_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  write_file_atomically(o.out / "report.html", stability_html(o.case_file.string(), maps, rows));
  fmt::print("{}\ntable: {}\nreport: {}\n", stability_markdown(maps, rows),
             (o.out / "stability.csv").string(), (o.out / "report.html").string());
  if (failed > 0)
    throw RunError(fmt::format("stability: {} of {} runs failed (a crash or a non-finite number; "
                               "see the 'why' column of {})",
                               failed, rows.size(), (o.out / "stability.csv").string()));
  return 0;
}

} // namespace sb::cli
