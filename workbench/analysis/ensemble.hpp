// Ensembles over lattice realizations: one lattice is one sample of a random lattice, so a lattice
// figure is given as the mean over N realizations with its standard deviation and the half-width of
// the 95 % confidence interval of the mean (Student's t with N - 1 degrees of freedom), and a gauge
// history as the mean and the envelope (min, max) of the N histories.
#pragma once

#include "workbench/output/gauge_record.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace sb {

/// The 97.5 % quantile of Student's t with `dof` >= 1 degrees of freedom (the 95 % two-sided
/// interval). Tabulated to 4 digits for dof <= 30, then the normal-limit series in 1/dof.
double student_t975(int dof);

struct EnsembleStat {
  double mean = 0;
  double sd = 0;   // sample standard deviation (N - 1); 0 for N = 1
  double ci95 = 0; // half-width of the 95 % confidence interval of the mean; 0 for N = 1
  std::vector<double> values;
};

/// Mean, sd and CI of `values` (at least one). Throws InputError when empty.
EnsembleStat ensemble_stat(const std::vector<double>& values);

/// {"mean", "sd", "ci95_half_width", "n", "values"} for one figure.
nlohmann::json ensemble_json(const EnsembleStat& s);

/// The ensemble of N figure sets of the same shape (summary.json's "gauges" or "between_gauges",
/// one per realization): every number present in all N sets is replaced by ensemble_json of its N
/// values; strings are kept from the first set; a number missing in some sets is dropped and named
/// under "missing" at that level (a figure a realization could not produce is not averaged).
nlohmann::json ensemble_figures(const std::vector<nlohmann::json>& sets);

/// The wave kind of one gauge pair over N runs (each run's between_gauges[].wave): the kind more
/// than half of the runs give, else "mixed" (which the sweep drops like any unsteady point), and a
/// why listing every run's kind with the first run's own reasons. An ensemble's point is steady
/// because most of its lattices say so, not because its first one does.
nlohmann::json ensemble_wave(const std::vector<nlohmann::json>& waves);

/// ensemble_figures of N runs' between_gauges, each pair's wave kind by ensemble_wave.
nlohmann::json ensemble_between_gauges(const std::vector<nlohmann::json>& pairs);

/// The same figure sets with each ensemble replaced by its mean: the shape a single run has, so
/// every reader of single-run figures reads the ensemble mean.
nlohmann::json ensemble_means(const nlohmann::json& ensemble);

struct RecordEnvelope {
  GaugeRecord mean, low, high;
};

/// Mean, min and max of N records (same gauge names) on a common grid of step `interval` from the
/// latest first sample to the earliest last sample, each record linearly interpolated onto it.
/// Throws InputError for no records, different gauge names or records that do not overlap.
RecordEnvelope record_envelope(const std::vector<GaugeRecord>& records, double interval);

} // namespace sb
