#include "workbench/run/driver.hpp"

#include "workbench/output/gauge_record.hpp"
#include "workbench/run/interrupt.hpp"
#include "workbench/run/progress.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>

namespace sb {

nlohmann::json to_json(const EnergyBalance& e) {
  return {{"kinetic_j", e.kinetic},     {"stored_j", e.stored},   {"dissipated_j", e.dissipated},
          {"numerical_j", e.numerical}, {"contact_j", e.contact}, {"total_j", e.total()}};
}

bool Model::stop_requested() {
  return interrupt_requested();
}

RunSettings run_settings(const Scene& scene, const RunContext& ctx) {
  RunSettings s;
  s.end_time = scene.end_time;
  s.gauge_interval = scene.output.gauge_interval;
  s.snapshot_interval = scene.output.snapshot_interval;
  s.out_dir = ctx.out_dir;
  s.progress = ctx.progress;
  return s;
}

namespace {

// When each output falls due. A step's end time is known before it is taken (Model::next_time),
// so the driver can tell the model what it will read; it decides again from the reached time.
class Cadence {
public:
  Cadence(const RunSettings& s, double dt)
      : rows_(s.gauge_interval > 0 ? s.gauge_interval : dt, s.end_time),
        end_(s.end_time * (1 - 1e-12)), snapshot_interval_(s.snapshot_interval),
        energy_interval_(s.end_time / energy_moments(s, dt)) {}

  /// An energy balance costs about one force evaluation: at most one per 20 steps (the
  /// headline continuum's 106 steps get 5 moments, the lattice's 400 steps 20).
  static int energy_moments(const RunSettings& s, double dt) {
    const double steps = dt > 0 ? s.end_time / dt : 0.0;
    return static_cast<int>(std::clamp(std::floor(steps / 20), 1.0,
                                       static_cast<double>(std::max(s.energy_moments, 1))));
  }

  GaugeResampler& rows() { return rows_; }
  bool is_end(double t) const { return t >= end_; }
  bool gauges_due(double t, double dt) const { return rows_.wants(t, dt); }
  bool fields_due(double t, double dt) const {
    return snapshot_interval_ > 0 && t >= next_fields_ * snapshot_interval_ - 1e-9 * dt;
  }
  bool history_due(double t) const { return t >= next_energy_ * energy_interval_; }
  StepOutputs at(double t, double dt) const {
    return {gauges_due(t, dt), fields_due(t, dt), history_due(t) || is_end(t)};
  }
  void fields_done() { ++next_fields_; }
  void history_done() { ++next_energy_; }

private:
  GaugeResampler rows_;
  double end_, snapshot_interval_, energy_interval_;
  unsigned int next_fields_ = 0, next_energy_ = 0;
};

} // namespace

MethodResult run_model(Model& model, const RunSettings& settings) {
  const auto t_loop = Clock::now();
  MethodResult result;
  result.method = model.name();
  result.gauges.names = model.gauge_names();
  const std::vector<std::string> warnings = model.warnings();
  if (model.writes_files())
    for (const auto& w : warnings)
      fmt::print(stderr, "shockbench: warning: {}\n", w);
  // The impact face rides along with the gauges (the same rows): its stress is appended to each
  // sample and split off again at each row.
  const double face_area = model.impact_area();
  const bool face = face_area > 0;
  const std::size_t n_gauges = result.gauges.names.size();
  if (face) result.impact_face.names = {"impact_face"};
  std::unique_ptr<GaugeCsvStream> csv, face_csv;
  if (model.writes_files() && !settings.out_dir.empty()) {
    csv = std::make_unique<GaugeCsvStream>(settings.out_dir / "gauges.csv", result.gauges.names);
    if (face)
      face_csv = std::make_unique<GaugeCsvStream>(settings.out_dir / "impact_face.csv",
                                                  result.impact_face.names);
  }

  Cadence cadence(settings, model.dt());
  std::vector<double> values, gauge_row, face_row(1);
  long sampled_step = -2;
  const auto sample = [&] {
    model.sample(values);
    if (face) values.push_back(model.impact_force() / face_area);
    cadence.rows().add(model.time(), model.dt(), values, sampled_step == model.steps() - 1,
                       [&](double t, const std::vector<double>& row) {
                         gauge_row.assign(row.begin(), row.begin() + n_gauges);
                         result.gauges.add_row(t, gauge_row);
                         if (csv) csv->write_row(t, gauge_row);
                         if (!face) return;
                         face_row[0] = row[n_gauges];
                         result.impact_face.add_row(t, face_row);
                         if (face_csv) face_csv->write_row(t, face_row);
                       });
    sampled_step = model.steps();
  };
  nlohmann::json history = nlohmann::json::array();
  const auto record_energy = [&](const EnergyBalance& e) {
    nlohmann::json j = to_json(e);
    j["time_s"] = model.time();
    history.push_back(j);
    cadence.history_done();
  };
  // After a step (or the start): read what is due at the time reached.
  const auto outputs = [&] {
    const double t = model.time(), dt = model.dt();
    if (cadence.gauges_due(t, dt)) sample();
    if (cadence.fields_due(t, dt)) {
      model.write_fields(model.fields_written());
      cadence.fields_done();
    }
  };

  model.start(cadence.at(0.0, model.dt()));
  const EnergyBalance e0 = model.energy();
  ProgressLine progress(model.name(), settings.progress && model.writes_files(), settings.end_time);
  outputs();
  record_energy(e0);
  bool interrupted = false;
  EnergyBalance e1 = e0;
  while (!cadence.is_end(model.time())) {
    // SIGINT / SIGTERM: the next step is the last (its outputs are read, rows so far flushed).
    const bool stop = model.stop_requested();
    StepOutputs next = cadence.at(model.next_time(), model.dt());
    next.energy = next.energy || stop;
    model.step(next);
    outputs();
    const bool last = stop || cadence.is_end(model.time());
    const bool moment = cadence.history_due(model.time());
    if (moment || last) {
      e1 = model.energy();
      if (moment) record_energy(e1);
    }
    progress.update(model.steps(), model.time());
    if (stop) {
      interrupted = true;
      break;
    }
  }
  progress.finish();
  const double loop_seconds = seconds_since(t_loop);

  nlohmann::json s = model.summary(loop_seconds);
  s["method"] = model.name();
  s["interrupted"] = interrupted;
  s["steps"] = model.steps();
  s["end_time_s"] = model.time();
  s["dt_s"] = model.dt();
  s["dt_stable_s"] = model.stable_dt();
  s["max_speed_m_s"] = model.max_speed();
  s["setup_time_s"] = model.setup_seconds();
  s["loop_time_s"] = loop_seconds;
  s["wall_time_s"] = model.setup_seconds() + loop_seconds;
  nlohmann::json energy = {{"initial", to_json(e0)}, {"final", to_json(e1)}};
  energy["balance_error"] = (e1.total() - e0.total()) / std::max(std::abs(e0.total()), 1e-300);
  energy["note"] = "kinetic = 1/2 v(n-1/2).M v(n+1/2); balance_error = total(end)/total(0) - 1";
  energy["history"] = history;
  s["energy"] = energy;
  s["snapshots"] = model.fields_written();
  s["warnings"] = warnings;
  if (face) s["impact_face"] = {{"area_m2", face_area}, {"file", "impact_face.csv"}};
  result.summary = s;
  return result;
}

} // namespace sb
