#include "app/commands.hpp"
#include "app/material_study.hpp"

#include "app/launcher.hpp"
#include "app/methods.hpp"
#include "workbench/analysis/compare.hpp"
#include "workbench/analysis/coupling_plan.hpp"
#include "workbench/analysis/ensemble.hpp"
#include "workbench/analysis/figure_error.hpp"
#include "workbench/analysis/gauge_analysis.hpp"
#include "workbench/analysis/history_error.hpp"
#include "workbench/analysis/run_summary.hpp"
#include "workbench/base/error.hpp"
#include "workbench/geometry/geometry.hpp"
#include "workbench/input/case_file.hpp"
#include "workbench/input/law_pairs.hpp"
#include "workbench/output/report.hpp"
#include "workbench/output/vtk_output.hpp"
#include "workbench/reference/scene_reference.hpp"
#include "workbench/run/interrupt.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <optional>

namespace sb::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kExactInterval = 1e-9; // s, rows of the exact history

// The mesh a method of this kind gets: tets at the particle size, hexes at the mesh size.
Mesh method_mesh(const Scene& s, MeshKind kind, const fs::path& cache) {
  const double size =
      kind == MeshKind::tetrahedral ? s.lattice.particle_size : s.continuum.mesh_size;
  return generate_mesh(s.geometry, s.geometry_parameters, size, kind, cache,
                       kind == MeshKind::tetrahedral ? s.lattice.realization : 0);
}

// The exact history analysed by the same gauge analysis as every method, so that differences
// compare like with like. In a shock match, a gauge at the far end of the shocked material has an
// exact arrival but no exact stress after it (the transmitted state needs the material's release,
// which the match does not trace): the wave speed to it comes from the exact arrivals.
nlohmann::json exact_figures(const Scene& s, const SceneReference& ref) {
  nlohmann::json f = gauge_figures(s, ref.record);
  if (f["between_gauges"].empty() && ref.elastic_plastic)
    for (std::size_t g = 1; g < ref.gauges.size(); ++g) {
      const auto &a = ref.gauges[g - 1], &b = ref.gauges[g];
      if (std::isfinite(b.arrival_time) && b.arrival_time > a.arrival_time &&
          b.arrival_time <= ref.valid_until * (1 + 1e-12))
        f["between_gauges"].push_back(
            {{"from", a.name},
             {"to", b.name},
             {"wave_speed_m_per_s", wave_speed(a.z, a.arrival_time, b.z, b.arrival_time)},
             {"from_exact_arrivals", true}});
    }
  // The impact face: a step to the matched state at the impact (the flyer's round trip later
  // the release arrives; the methods' window plateau ends before it). None where the scene is
  // not confined: the face is then compared between the methods alone.
  if (const double face = ref.impact_face_stress(); face > 0)
    f["impact_face"] = {{"arrival_s", ref.impact_time},
                        {"peak_Pa", face},
                        {"plateau_Pa", face},
                        {"plateau_window_Pa", face}};
  return f;
}

nlohmann::json exact_json(const Scene& s, const SceneReference& ref) {
  if (!ref.available()) return {{"kind", ref.kind}, {"unavailable", ref.why}};
  nlohmann::json j;
  j["kind"] = ref.kind;
  j["what"] = ref.why;
  j["figures"] = exact_figures(s, ref);
  j["impact_time_s"] = ref.impact_time;
  j["valid_until_s"] = ref.valid_until;
  j["valid_until_reason"] = ref.valid_until_reason;
  j["impact_stress_Pa"] = ref.history.impact_stress;
  for (const auto& g : ref.gauges)
    j["gauges"][g.name] = {{"z_m", g.z},
                           {"arrival_s", g.arrival_time},
                           {"plateau_Pa", g.plateau_stress},
                           {"plateau_until_s", g.plateau_until}};
  if (ref.shock)
    j["shock_match"] = {{"up_m_per_s", ref.shock->up},
                        {"Us_m_per_s", ref.shock->Us},
                        {"stress_Pa", ref.shock->stress}};
  if (const auto& ep = ref.elastic_plastic) {
    const auto side = [](const TwoWaveState& w) {
      return nlohmann::json{{"stress_Pa", w.stress},
                            {"compression", w.eta},
                            {"two_waves", w.two_waves},
                            {"precursor_stress_Pa", w.precursor_stress},
                            {"precursor_speed_m_per_s", w.precursor_speed},
                            {"shock_speed_m_per_s", w.shock_speed}};
    };
    j["elastic_plastic_match"] = {{"contact_velocity_m_per_s", ep->contact_velocity},
                                  {"target", side(ep->target)},
                                  {"flyer", side(ep->flyer)}};
  }
  return j;
}

void print_reference(const SceneReference& ref) {
  if (!ref.available()) {
    fmt::print("{}\n", ref.why);
    return;
  }
  fmt::print("exact 1D reference (uniaxial strain): {}; impact at {:.4f} us, valid until {:.4f} us "
             "({})\n",
             ref.why, ref.impact_time * 1e6, ref.valid_until * 1e6, ref.valid_until_reason);
  fmt::print("  layers:");
  for (size_t i = 0; i < ref.layers.size(); ++i)
    fmt::print(" {} {:.3f} mm (Z = {:.4g} MRayl)", ref.layer_bodies[i],
               ref.layers[i].thickness * 1e3,
               ref.layers[i].density * ref.layers[i].longitudinal_speed * 1e-6);
  fmt::print("\n  impact stress (elastic match): {:.4f} GPa\n", ref.history.impact_stress * 1e-9);
  if (ref.shock)
    fmt::print("  shock match flyer -> {}: up = {:.2f} m/s, Us = {:.1f} m/s, sigma = {:.4f} GPa\n",
               ref.layer_bodies[1], ref.shock->up, ref.shock->Us, ref.shock->stress * 1e-9);
  fmt::print("  {:<10} {:>10} {:>14} {:>16}\n", "gauge", "z [mm]", "arrival [us]", "plateau [GPa]");
  for (const auto& g : ref.gauges)
    fmt::print("  {:<10} {:>10.3f} {:>14.4f} {:>16.4f}\n", g.name, g.z * 1e3, g.arrival_time * 1e6,
               g.plateau_stress * 1e-9);
}

} // namespace

void prepare_out_dir(const fs::path& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw InputError(
        fmt::format("--out {}: is a file; expected a folder (new or existing)", out.string()));
  fs::create_directories(out, ec);
  if (ec)
    throw InputError(
        fmt::format("--out {}: cannot create the folder: {}", out.string(), ec.message()));
  const fs::path probe = out / ".shockbench-write-test";
  {
    std::ofstream f(probe);
    if (!f)
      throw InputError(fmt::format("--out {}: cannot write into the folder: {}", out.string(),
                                   std::generic_category().message(errno)));
  }
  fs::remove(probe, ec);
}

int check(const Options& o) {
  const Scene s = load_scene(o.case_file, o.overrides, o.cache_dir);
  // Every method's laws and sizes first: a refusal is the one line check prints.
  std::vector<std::string> warnings;
  for (const auto& [name, m] : methods())
    if (m.validate)
      for (const auto& w : m.validate(s))
        warnings.push_back(w);
  for (const auto& w : law_pair_warnings(s))
    warnings.push_back(w);
  fmt::print("case {}: {}\n", o.case_file.string(), s.geometry.string());
  fmt::print("  {:<9} {:<8} {:<13} {:>9} {:>6} {:>9} {:>8} {:>11} {:<10} {:<9}\n", "body", "card",
             "elastic set", "E [GPa]", "nu", "rho", "c_L", "V [mm^3]", "lattice", "continuum");
  for (const auto& b : s.bodies)
    fmt::print("  {:<9} {:<8} {:<13} {:>9.2f} {:>6.3f} {:>9.0f} {:>8.0f} {:>11.1f} {:<10} {:<9}\n",
               b.name, b.material.name, b.elastic_set, b.elastic.E * 1e-9, b.elastic.nu,
               b.material.density, longitudinal_wave_speed(b.elastic, b.material.density),
               b.volume * 1e9, b.lattice_law, b.continuum_law);
  for (const auto& b : s.bodies)
    fmt::print("  laws of {}: {}\n", b.name, law_pair_description(b));
  fmt::print("  impact: {} at {:.1f} m/s; end time {:.3f} us\n", s.flyer, s.impact_velocity,
             s.end_time * 1e6);
  for (const auto& g : s.gauges)
    fmt::print("  gauge {}: surface {} at z = {:.3f} mm, radius {:.3f} mm, area {:.3f} mm^2\n",
               g.name, g.surface, g.plane.center[2] * 1e3, g.radius * 1e3,
               M_PI * g.radius * g.radius * 1e6);
  for (const auto& r : s.roller_surfaces)
    fmt::print("  rollers on {}\n", r);
  for (const auto& w : warnings)
    fmt::print("  warning: {}\n", w);

  for (const auto& [name, m] : methods())
    if (m.describe) fmt::print("{}", m.describe(s, o.cache_dir));
  const Mesh hex = method_mesh(s, MeshKind::hexahedral, o.cache_dir);
  fmt::print("  continuum at h = {:.3f} mm: {} hexahedra, {} nodes; the cards' raw lattice "
             "deformations over continuum.bond_length = {:.4g} mm\n",
             s.continuum.mesh_size * 1e3, hex.n_cells(), hex.nodes.size(),
             s.continuum.bond_length * 1e3);
  if (s.coupling)
    fmt::print("{}",
               describe_coupling_plan(
                   s, plan_coupling(s, method_mesh(s, MeshKind::tetrahedral, o.cache_dir), hex)));
  fmt::print("  methods in this build: {}\n", method_names());
  fmt::print("ok\n");
  return 0;
}

int mesh(const Options& o) {
  const Scene s = load_scene(o.case_file, o.overrides, o.cache_dir);
  if (o.method != "lattice" && o.method != "continuum")
    throw InputError(fmt::format("--method '{}': expected lattice | continuum", o.method));
  const Mesh m = method_mesh(
      s, o.method == "lattice" ? MeshKind::tetrahedral : MeshKind::hexahedral, o.cache_dir);
  write_mesh_vtu(m, o.out);
  fmt::print("wrote {} ({} nodes, {} cells)\n", o.out.string(), m.nodes.size(), m.n_cells());
  return 0;
}

int analytic(const Options& o) {
  const Scene s = load_scene(o.case_file, o.overrides, o.cache_dir);
  const SceneReference ref = scene_reference(s, kExactInterval);
  print_reference(ref);
  if (!o.out.empty()) {
    if (ref.available()) write_gauge_csv(ref.record, o.out / "exact" / "gauges.csv");
    nlohmann::json summary;
    summary["case"] = o.case_file.string();
    summary["exact"] = exact_json(s, ref);
    write_file_atomically(o.out / "summary.json", summary.dump(2) + "\n");
    write_file_atomically(o.out / "scene.toml", s.resolved_toml);
    fmt::print("wrote {}\n",
               (o.out / (ref.available() ? "exact/gauges.csv" : "summary.json")).string());
  }
  return 0;
}

namespace {

// The exact reference a method's run is measured against: its history and its figures.
struct ExactGauges {
  GaugeRecord record;
  nlohmann::json figures;
};

// The impact face's figures (the gauge figures of its record) beside the driver's area and file,
// and the window plateau's error against the exact face stress where there is one.
nlohmann::json impact_face_figures(const Scene& s, const MethodResult& r,
                                   const std::optional<ExactGauges>& exact) {
  nlohmann::json face = r.summary["impact_face"];
  face.update(gauge_figures(s, r.impact_face)["gauges"]["impact_face"]);
  if (exact && exact->figures.contains("impact_face") && face.contains("plateau_window_Pa"))
    face["plateau_window_error"] = face["plateau_window_Pa"].get<double>() /
                                       exact->figures["impact_face"]["plateau_Pa"].get<double>() -
                                   1;
  return face;
}

struct MethodRun {
  GaugeRecord gauges;
  nlohmann::json summary; // the method's own keys, its gauge figures and history errors
};

// Runs one method of scene s into `dir` (dir/gauges.csv) and reduces its gauges to figures.
MethodRun run_one(const Scene& s, const Options& o, const std::string& name, const fs::path& dir,
                  const std::optional<ExactGauges>& exact) {
  const bool writer = launcher_rank() == 0;
  RunContext ctx;
  ctx.out_dir = dir;
  ctx.cache_dir = o.cache_dir;
  ctx.threads = o.threads;
  ctx.progress = !o.quiet && writer;
  if (writer) fs::create_directories(ctx.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  MethodResult r = method_entry(name).run(s, ctx);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The driver streamed dir/gauges.csv (workbench/run/driver.hpp).
  nlohmann::json j = r.summary;
  if (!j.contains("wall_time_s")) j["wall_time_s"] = wall;
  const nlohmann::json fig = gauge_figures(s, r.gauges);
  j["gauges"] = fig["gauges"];
  j["between_gauges"] = fig["between_gauges"];
  if (!r.impact_face.names.empty()) j["impact_face"] = impact_face_figures(s, r, exact);
  if (exact) {
    j["history_error"] = history_errors(exact->record, r.gauges);
    j["figure_error"] = figure_errors(exact->figures, fig);
  }
  if (writer)
    fmt::print("{}: {} steps, dt = {:.4g} ns, wall {:.2f} s -> {}\n", name, j.value("steps", 0L),
               j.value("dt_s", 0.0) * 1e9, wall, (ctx.out_dir / "gauges.csv").string());
  return {r.gauges, j};
}

// The lattice over realizations r0 ... r0 + N - 1 (r0 = the scene's lattice.realization), each into
// DIR/lattice/r<r>/; DIR/lattice/gauges.csv is the mean history, gauges_low.csv / gauges_high.csv
// its envelope. The summary's figures are the ensemble means; "ensemble" holds mean, sd, 95 % CI
// and every run's value of each figure, "runs" each run's own summary.
nlohmann::json run_realizations(const Scene& s, const Options& o,
                                const std::optional<ExactGauges>& exact,
                                std::vector<ReportSource>* records) {
  const long r0 = s.lattice.realization;
  if (r0 < 1)
    throw InputError(fmt::format("--realizations {}: lattice.realization = {} is gmsh's mesh as "
                                 "is, not one of a family; set lattice.realization >= 1",
                                 o.realizations, r0));
  std::vector<GaugeRecord> histories;
  std::vector<nlohmann::json> gauges, pairs, errors, figure_errs, faces, runs;
  double wall = 0;
  for (long r = r0; r < r0 + o.realizations && !interrupt_requested(); ++r) {
    std::vector<std::string> overrides = o.overrides;
    overrides.push_back(fmt::format("lattice.realization={}", r));
    const Scene sr = load_scene(o.case_file, overrides, o.cache_dir);
    if (!o.quiet)
      fmt::print(stderr, "lattice realization {} ({} of {})\n", r, r - r0 + 1, o.realizations);
    const fs::path dir = o.out / "lattice" / fmt::format("r{}", r);
    MethodRun run = run_one(sr, o, "lattice", dir, exact);
    write_file_atomically(dir / "scene.toml", sr.resolved_toml);
    histories.push_back(run.gauges);
    gauges.push_back(run.summary["gauges"]);
    pairs.push_back(run.summary["between_gauges"]);
    if (run.summary.contains("history_error")) errors.push_back(run.summary["history_error"]);
    if (run.summary.contains("figure_error")) figure_errs.push_back(run.summary["figure_error"]);
    if (run.summary.contains("impact_face")) faces.push_back(run.summary["impact_face"]);
    wall += run.summary.value("wall_time_s", 0.0);
    run.summary["realization"] = r;
    runs.push_back(run.summary);
  }
  const RecordEnvelope env = record_envelope(histories, s.output.gauge_interval);
  write_gauge_csv(env.mean, o.out / "lattice" / "gauges.csv");
  write_gauge_csv(env.low, o.out / "lattice" / "gauges_low.csv");
  write_gauge_csv(env.high, o.out / "lattice" / "gauges_high.csv");
  nlohmann::json j;
  nlohmann::json e;
  e["realizations"] = {r0, r0 + o.realizations - 1};
  e["gauges"] = ensemble_figures(gauges);
  e["between_gauges"] = ensemble_between_gauges(pairs); // each wave: the kind most runs give
  if (errors.size() == runs.size()) e["history_error"] = ensemble_figures(errors);
  j["gauges"] = ensemble_means(e["gauges"]);
  j["between_gauges"] = ensemble_means(e["between_gauges"]);
  if (e.contains("history_error")) j["history_error"] = ensemble_means(e["history_error"]);
  if (figure_errs.size() == runs.size()) {
    e["figure_error"] = ensemble_figures(figure_errs);
    j["figure_error"] = ensemble_means(e["figure_error"]);
  }
  if (!faces.empty() && faces.size() == runs.size()) {
    e["impact_face"] = ensemble_figures(faces);
    j["impact_face"] = ensemble_means(e["impact_face"]);
  }
  j["ensemble"] = e;
  j["runs"] = runs;
  j["wall_time_s"] = wall;
  for (const char* key : {"steps", "dt_s", "particles", "bonds"})
    if (runs.front().contains(key)) j[key] = runs.front()[key];
  if (records)
    records->push_back({"lattice", env.mean, env.low, env.high, static_cast<int>(o.realizations)});
  return j;
}

// Runs the exact reference and each chosen method into o.out; returns summary.json's content.
nlohmann::json run_methods(const Scene& s, const Options& o, const std::vector<std::string>& chosen,
                           std::vector<ReportSource>* records) {
  // Under an MPI launch every rank computes (the distributed methods share the work) and rank 0
  // alone writes and prints.
  const bool writer = launcher_rank() == 0;
  if (launcher_size() > 1)
    for (const auto& name : chosen)
      if (!method_entry(name).distributed)
        throw InputError(fmt::format("--method {}: started as {} MPI processes, but the {} runs "
                                     "on one (run it without mpirun; distributed: {})",
                                     name, launcher_size(), name, method_names(true)));
  const auto write_text = [&](const fs::path& file, const std::string& text) {
    if (writer) write_file_atomically(file, text);
  };
  const auto write_gauges = [&](const GaugeRecord& r, const fs::path& file) {
    if (writer) write_gauge_csv(r, file);
  };
  // Every law of every chosen method is read before the first one runs, so a card that one
  // method cannot use stops the run at once, not after the others.
  nlohmann::json summary;
  summary["case"] = o.case_file.string();
  summary["warnings"] = nlohmann::json::array();
  for (const auto& name : chosen)
    if (method_entry(name).validate)
      for (const auto& w : method_entry(name).validate(s))
        summary["warnings"].push_back(w);
  if (writer) fs::create_directories(o.out);
  write_text(o.out / "scene.toml", s.resolved_toml);
  if (writer)
    for (const auto& w : summary["warnings"])
      fmt::print(stderr, "shockbench: warning: {}\n", w.get<std::string>());
  std::optional<ExactGauges> exact;
  try {
    const SceneReference ref = scene_reference(s, kExactInterval);
    summary["exact"] = exact_json(s, ref);
    if (ref.available()) {
      write_gauges(ref.record, o.out / "exact" / "gauges.csv");
      exact = ExactGauges{ref.record, summary["exact"]["figures"]};
      if (records) records->push_back({"exact", ref.record});
    } else if (writer) {
      fmt::print(stderr, "shockbench: note: {}\n", ref.why);
    }
  } catch (const InputError& e) {
    summary["exact"] = {{"unavailable", e.what()}};
  }
  for (size_t i = 0; i < chosen.size(); ++i) {
    const std::string& name = chosen[i];
    if (writer && !o.quiet) fmt::print(stderr, "method {} of {}: {}\n", i + 1, chosen.size(), name);
    if (name == "lattice" && o.realizations > 1) {
      summary["methods"][name] = run_realizations(s, o, exact, records);
    } else {
      MethodRun r = run_one(s, o, name, o.out / name, exact);
      summary["methods"][name] = r.summary;
      if (records) records->push_back({name, r.gauges});
    }
    // After SIGINT / SIGTERM the method that was going stopped at the end of a step with its
    // gauges and summary; the methods after it do not start.
    summary["interrupted"] = interrupt_requested();
    write_text(o.out / "summary.json", summary.dump(2) + "\n");
    if (interrupt_requested()) {
      throw Interrupted(fmt::format("{} stopped at the end of a step; what it had is in {}", name,
                                    o.out.string()));
    }
  }
  if (!s.experiment_gauges.empty()) {
    const GaugeRecord exp = read_gauge_csv(s.experiment_gauges);
    summary["methods"]["experiment"] = gauge_figures(s, exp);
    summary["methods"]["experiment"]["file"] = s.experiment_gauges.string();
    if (records) records->push_back({"experiment", exp});
  }
  write_text(o.out / "summary.json", summary.dump(2) + "\n");
  return summary;
}

} // namespace

int run(const Options& o) {
  const Scene s = load_scene(o.case_file, o.overrides, o.cache_dir);
  const nlohmann::json summary = run_methods(s, o, chosen_methods(o.method, s), nullptr);
  if (launcher_rank() != 0) return 0;
  fmt::print("{}", comparison_table(summary));
  fmt::print("results in {}\n", o.out.string());
  return 0;
}

int compare(const Options& o) {
  const Scene s = load_scene(o.case_file, o.overrides, o.cache_dir);
  std::vector<ReportSource> records;
  nlohmann::json summary = run_methods(s, o, chosen_methods("all", s), &records);
  summary["differences"] = differences(summary);
  summary["material"] = compare_material_points(s, o);
  write_file_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", comparison_table(summary));
  write_compare_report(o.out, summary, records);
  fmt::print("report: {}\n", (o.out / "report.html").string());
  return 0;
}

} // namespace sb::cli
