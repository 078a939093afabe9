#include "lattice/lattice_run.hpp"

#include "lattice/lattice_checks.hpp"
#include "lattice/lattice_scene.hpp"
#include "lattice/lattice_snapshots.hpp"
#include "lattice/lattice_solver.hpp"
#include "lattice/lattice_summary.hpp"
#include "lattice/law_parameters.hpp"
#include "workbench/error.hpp"
#include "workbench/gauge_record.hpp"
#include "workbench/interrupt.hpp"
#include "workbench/progress.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

namespace sb::lattice {
std::vector<std::string> validate(const Scene& scene) {
  for (const auto& b : scene.bodies) // law parameters scale with d; their checks do not
    resolve_law_parameters(b, b.lattice_law.empty() ? "elastic" : b.lattice_law,
                           scene.lattice.particle_size);
  return scene_warnings(scene);
}

nlohmann::json describe(const Scene& scene, const std::filesystem::path& cache_dir) {
  SceneModel model = build_scene_model(scene, cache_dir, 1);
  nlohmann::json j = describe_model(scene, model, 1);
  auto groups = make_bond_groups(model.lattice, model.laws, model.parameters);
  Solver solver(std::move(model.lattice), std::move(groups), std::move(model.rollers),
                model.settings);
  j["time_step"] = time_step_json(solver);
  j["steps_estimate"] = estimated_steps(scene, solver);
  j["dt_in_contact_s"] = solver.dt_in_flush_contact();
  j["warnings"] = run_length_warnings(scene, solver);
  return j;
}

MethodResult run(const Scene& scene, const RunContext& ctx) {
  const auto t0 = Clock::now();
  const int threads = std::max(1, ctx.threads);
  SceneModel model = build_scene_model(scene, ctx.cache_dir, threads);
  nlohmann::json summary = describe_model(scene, model, threads);
  const double setup_lattice = seconds_since(t0);

  auto groups = make_bond_groups(model.lattice, model.laws, model.parameters);
  const BondGauges gauges(model.lattice, model.gauges, model.gauge_slab, model.gauge_kind);
  Solver solver(std::move(model.lattice), std::move(groups), std::move(model.rollers),
                model.settings);
  if (ctx.progress)
    fmt::print(stderr,
               "lattice: {} particles, {} bonds, d = {:.4g} mm; dt = {:.4g} ns = {} x the "
               "Gershgorin bound {:.4g} ns; shear '{}', alpha '{}'\n",
               solver.lattice().particle_count(), solver.lattice().bond_count(),
               solver.lattice().mean_bond_length() * 1e3, solver.dt() * 1e9,
               scene.lattice.dt_safety, solver.bound().dt_critical * 1e9, scene.lattice.shear_form,
               scene.lattice.alpha_mode);

  const std::vector<std::string> warnings = run_length_warnings(scene, solver);
  for (const auto& w : warnings)
    fmt::print(stderr, "shockbench: warning: {}\n", w);

  MethodResult result;
  result.method = "lattice";
  result.gauges.names = gauges.names();
  GaugeCsvStream csv(ctx.out_dir / "gauges.csv", gauges.names());
  SnapshotWriter snapshots(ctx.out_dir, scene.output.snapshot_interval);
  std::vector<double> values;
  // Rows at multiples of output.gauge_interval, interpolated between the steps around them.
  GaugeResampler rows(scene.output.gauge_interval, scene.end_time);
  long sampled_step = -2;
  double max_speed = 0; // largest particle speed at the gauge rows' steps
  const auto sample = [&] {
    // Throws with the particle's story before a NaN reaches a row.
    max_speed = std::max(max_speed, solver.check_stability());
    gauges.evaluate(solver.lattice(), solver.bond_forces(), values);
    rows.add(solver.time(), solver.dt(), values, sampled_step == solver.steps() - 1,
             [&](double t, const std::vector<double>& row) {
               csv.write_row(t, row);
               result.gauges.add_row(t, row);
             });
    sampled_step = solver.steps();
  };

  const auto t_loop = Clock::now();
  solver.start(model.initial_velocity);
  const EnergyBalance e0 = solver.energy();
  ProgressLine progress("lattice", ctx.progress, scene.end_time);
  sample();
  if (snapshots.due(0)) snapshots.write(solver);
  // Energy balance at 20 moments of the run (each costs about one force evaluation).
  nlohmann::json energy_history = nlohmann::json::array();
  const double energy_interval = scene.end_time / 20;
  double next_energy = energy_interval;
  const auto record_energy = [&] {
    nlohmann::json e = energy_json(solver.energy());
    e["time_s"] = solver.time();
    energy_history.push_back(e);
  };
  record_energy();
  bool interrupted = false;
  while (solver.time() < scene.end_time * (1 - 1e-12)) {
    solver.step();
    if (rows.wants(solver.time(), solver.dt())) sample();
    // SIGINT / SIGTERM: stop at the end of this step; the rows so far are flushed.
    if (interrupt_requested()) {
      interrupted = true;
      break;
    }
    if (snapshots.due(solver.time())) snapshots.write(solver);
    if (solver.time() >= next_energy) {
      record_energy();
      next_energy += energy_interval;
    }
    progress.update(solver.steps(), solver.time());
  }
  progress.finish();
  const double loop_wall = seconds_since(t_loop);
  const EnergyBalance e1 = solver.energy();

  summary["method"] = "lattice";
  summary["interrupted"] = interrupted;
  summary["threads"] = threads;
  summary["steps"] = solver.steps();
  summary["max_speed_m_s"] = max_speed;
  summary["end_time_s"] = solver.time();
  summary["dt_s"] = solver.dt();
  summary["time_step"] = time_step_json(solver);
  summary["setup_time_s"] = setup_lattice;
  summary["loop_time_s"] = loop_wall;
  summary["wall_time_s"] = seconds_since(t0);
  const double updates = static_cast<double>(solver.steps()) * solver.lattice().bond_count();
  summary["bond_updates_per_s"] = loop_wall > 0 ? updates / loop_wall : 0.0;
  nlohmann::json energy = {{"initial", energy_json(e0)}, {"final", energy_json(e1)}};
  const double scale = std::max(std::abs(e0.total()), 1e-300);
  energy["balance_error"] = (e1.total() - e0.total()) / scale;
  energy["note"] = "kinetic = 1/2 m v(n-1/2).v(n+1/2); balance_error = total(end)/total(0) - 1";
  if (scene.lattice.shear_form == "paper")
    energy["paper_shear_energy_growth"] = energy["balance_error"];
  energy["history"] = energy_history;
  summary["energy"] = energy;
  std::size_t broken = 0;
  nlohmann::json broken_per_body = nlohmann::json::object();
  for (const auto& g : solver.groups()) {
    broken += g->broken_count();
    broken_per_body[solver.lattice().body_names[solver.lattice().bonds.body[g->begin()]]] =
        g->broken_count();
  }
  summary["broken_bonds"] = broken;
  summary["broken_bonds_per_body"] = broken_per_body;
  const double t_contact = solver.first_contact_time();
  summary["contact"] = {{"first_contact_time_s",
                         t_contact >= 0 ? nlohmann::json(t_contact) : nlohmann::json(nullptr)},
                        {"stiffness_factor", scene.lattice.contact_stiffness_factor},
                        {"rebuilds", solver.contact().rebuilds()},
                        {"active_at_end", solver.active_contacts()},
                        {"depth_m", solver.contact().depth()},
                        {"skin_m", solver.contact().skin()}};
  nlohmann::json gauge_setup = nlohmann::json::array();
  for (std::size_t g = 0; g < gauges.size(); ++g)
    gauge_setup.push_back({{"name", gauges.names()[g]},
                           {"bonds_cut", gauges.bonds_cut(g)},
                           {"kind", scene.lattice.gauge_kind},
                           {"slab_m", model.gauge_slab}});
  summary["gauge_setup"] = gauge_setup;
  summary["snapshots"] = snapshots.count();
  summary["warnings"] = warnings;
  result.summary = summary;
  return result;
}

} // namespace sb::lattice
