// The one time loop every method runs through (model.hpp): start, steps to the end time, the
// gauge rows at the output cadence (resampled to exact times, gauge_record.hpp), snapshots, the
// energy history, the progress line, SIGINT / SIGTERM, gauges.csv (streamed once, a flushed row at
// a time, so an interrupted run stays readable), impact_face.csv (the same rows, when the model has
// a flyer contact) and the summary's common keys.
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/run/method.hpp"
#include "workbench/run/model.hpp"

#include <filesystem>

namespace sb {

struct RunSettings {
  double end_time = 0;          // s
  double gauge_interval = 0;    // s between gauges.csv rows; <= 0: every step
  double snapshot_interval = 0; // s between field snapshots; <= 0: none
  int energy_moments =
      20; // the energy balance at up to this many moments (plus t = 0), at most one per 20 steps
  std::filesystem::path out_dir; // gauges.csv goes here (empty: no file)
  bool progress = false;         // progress line on stderr (step, simulated time, ETA)
};

/// The scene's end time and output cadence with the context's folder and progress flag.
RunSettings run_settings(const Scene& scene, const RunContext& ctx);

/// Runs a model that is set up to settings.end_time. The summary holds the driver's keys
/// (method, steps, dt_s, end_time_s, interrupted, setup/loop/wall times, max_speed_m_s, energy
/// {initial, final, balance_error, history}, snapshots, warnings) and the model's own.
/// Throws what the model throws (RunError on instability).
MethodResult run_model(Model& model, const RunSettings& settings);

} // namespace sb
