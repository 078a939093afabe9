// `shockbench sweep CASE --vary KEY=V1,V2 [--vary ...] --out DIR`: the grid, one table, and the
// studies the grid serves (Hugoniot, resolution, porosity).
#include "app/commands.hpp"
#include "app/methods.hpp"
#include "app/sweep_runner.hpp"
#include "workbench/analysis/compare.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/mesh_cache.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/output/atomic_file.hpp"
#include "workbench/output/gauge_record.hpp"
#include "workbench/output/sweep_report.hpp"

#include <fmt/format.h>

namespace sb::cli {
namespace fs = std::filesystem;
namespace {

std::vector<std::vector<std::pair<std::string, std::string>>>
grid(const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  std::vector<std::vector<std::pair<std::string, std::string>>> points{{}};
  for (const auto& [key, values] : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points)
      for (const auto& v : values) {
        auto q = p;
        q.push_back({key, v});
        next.push_back(q);
      }
    points = next;
  }
  return points;
}

// One flat row of the sweep table.
nlohmann::json table_row(const SweepJob& job, const nlohmann::json& m) {
  nlohmann::json row;
  for (const auto& [k, v] : job.point)
    row[k] = v;
  row["method"] = job.method;
  row["run"] = job.dir.filename().string();
  for (const char* k :
       {"wall_time_s", "steps", "dt_s", "particles", "bonds", "cells", "dofs", "max_rss_MiB"})
    if (m.contains(k)) row[k] = m[k];
  if (m.contains("gauges"))
    for (const auto& [g, f] : m["gauges"].items())
      for (const char* q :
           {"arrival_s", "peak_Pa", "plateau_Pa", "plateau_window_Pa", "rise_time_s"}) {
        if (f.contains(q)) row[g + "." + q] = f[q];
        // An ensemble's figure is its mean; its 95 % CI half-width goes beside it.
        const nlohmann::json::json_pointer ci("/ensemble/gauges/" + g + "/" + q +
                                              "/ci95_half_width");
        if (m.contains(ci)) row[g + "." + q + "_ci95"] = m[ci];
      }
  if (m.contains("history_error"))
    for (const auto& [g, e] : m["history_error"].items())
      row[g + ".history_error"] = e;
  // Figure errors against the exact reference (figure_error.hpp), with an ensemble's CI.
  if (m.contains("figure_error"))
    for (const auto& [g, errs] : m["figure_error"].items())
      for (const auto& [q, e] : errs.items()) {
        const std::string col = (g == "between_gauges" ? std::string() : g + ".") + q + "_error";
        row[col] = e;
        const nlohmann::json::json_pointer ci("/ensemble/figure_error/" + g + "/" + q +
                                              "/ci95_half_width");
        if (m.contains(ci)) row[col + "_ci95"] = m[ci];
      }
  if (m.contains("between_gauges") && !m["between_gauges"].empty()) {
    const auto& p = m["between_gauges"][0];
    if (p.contains("layer")) row["hugoniot.layer"] = p["layer"];
    if (p.contains("wave")) {
      row["hugoniot.wave"] = p["wave"].value("kind", std::string("unknown"));
      row["hugoniot.wave_why"] = p["wave"].value("why", std::string());
    }
    for (const auto& q : compared_pair_quantities()) {
      if (p.contains(q)) row["hugoniot." + q] = p[q];
      const nlohmann::json::json_pointer ci("/ensemble/between_gauges/0/" + q + "/ci95_half_width");
      if (m.contains(ci)) row["hugoniot." + q + "_ci95"] = m[ci];
    }
  }
  return row;
}

} // namespace

int sweep(const Options& o, std::vector<std::string> vary, int parallel) {
  const Scene base = load_scene_without_geometry(o.case_file, o.overrides);
  if (vary.empty()) vary = base.sweep_axes;
  if (vary.empty())
    throw InputError(
        fmt::format("{}: no sweep.vary in the case and no --vary given", o.case_file.string()));
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  for (const auto& v : vary)
    axes.push_back(parse_vary(v));
  const std::vector<std::string> chosen = chosen_methods(o.method, base);

  std::vector<SweepJob> jobs;
  for (const auto& point : grid(axes)) {
    SweepJob job;
    job.point = point;
    job.overrides = o.overrides;
    for (const auto& [k, v] : point)
      for (const auto& key : linked_keys(k))
        job.overrides.push_back(key + "=" + v);
    // Validates the point now (bad keys stop the sweep before anything runs) and names its run
    // by everything it depends on, so only an unchanged run is reused.
    const Scene s = load_scene_without_geometry(o.case_file, job.overrides);
    for (const auto& m : chosen) {
      SweepJob j = job;
      j.method = m;
      j.realizations = m == "lattice" ? o.realizations : 1;
      j.dir = o.out / "runs" / (m + "-" + reuse_key(s, m, j.realizations));
      jobs.push_back(j);
    }
  }
  fmt::print(stderr, "[sweep] {} runs ({} points x {} methods), {} at a time\n", jobs.size(),
             jobs.size() / chosen.size(), chosen.size(), parallel);
  const auto results = run_sweep_jobs(jobs, o.case_file, o.cache_dir, parallel);

  std::vector<nlohmann::json> rows;
  for (size_t i = 0; i < jobs.size(); ++i)
    rows.push_back(table_row(jobs[i], results[i]));
  write_file_atomically(o.out / "sweep.csv", sweep_csv(rows));
  nlohmann::json summary;
  summary["case"] = o.case_file.string();
  summary["axes"] = nlohmann::json::object();
  for (const auto& [k, v] : axes)
    summary["axes"][k] = v;
  summary["rows"] = rows;
  summary["studies"] = sweep_studies(rows, axes);
  // The card's own Hugoniot of the layer the Hugoniot points are measured in, where it has one.
  if (summary["studies"].contains("hugoniot")) {
    const Scene s = load_scene_without_geometry(o.case_file, o.overrides);
    for (const auto& r : rows)
      if (r.contains("hugoniot.layer")) {
        const int b = s.body_index(r["hugoniot.layer"].get<std::string>());
        if (b >= 0 && s.bodies[b].material.eos)
          summary["studies"]["hugoniot_card"] = {{"layer", s.bodies[b].name},
                                                 {"material", s.bodies[b].material.name},
                                                 {"C0_m_per_s", s.bodies[b].material.eos->C0},
                                                 {"s", s.bodies[b].material.eos->s},
                                                 {"source", s.bodies[b].material.source}};
        break;
      }
  }
  write_file_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", sweep_table(summary));
  write_sweep_report(o.out, summary);
  fmt::print("table: {}\nreport: {}\n", (o.out / "sweep.csv").string(),
             (o.out / "report.html").string());
  return 0;
}

} // namespace sb::cli
