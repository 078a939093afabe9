// Time series of every gauge of one run: the output contract shared by all methods.
// gauges.csv: column `time_s`, then one column per gauge by name; stress in Pa, compressive
// positive.
#pragma once

#include "workbench/output/atomic_file.hpp"
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sb {

struct GaugeRecord {
  std::vector<std::string> names;          // one per gauge, in column order
  std::vector<double> time;                // s
  std::vector<std::vector<double>> stress; // stress[g][k]: gauge g at time[k], Pa, compression > 0

  void add_row(double t, const std::vector<double>& values);
  std::vector<double> column(const std::string& name) const; // throws std::out_of_range
  size_t gauge_index(const std::string& name) const;         // throws std::out_of_range
};

/// Writes the whole record atomically (to a temporary file, then renamed).
void write_gauge_csv(const GaugeRecord& r, const std::filesystem::path& file);

/// Reads a gauges.csv written by any method (or an exact history). Throws InputError.
GaugeRecord read_gauge_csv(const std::filesystem::path& file);

/// The rows of a run's gauges.csv at t = 0, interval, 2 interval, ... <= end, from samples taken at
/// the solver's own times: each row is the linear interpolation between the samples before and
/// after it (when those are consecutive steps), so every method writes the same cadence whatever
/// its time step. A solver samples at step time t whenever wants(t, dt) (the step before a row
/// and the step that reaches it).
class GaugeResampler {
public:
  GaugeResampler(double interval, double end) : interval_(interval), end_(end) {}
  double next_time() const { return static_cast<double>(next_) * interval_; }
  bool wants(double t, double dt) const { return t + dt > next_time() * (1 - 1e-12); }
  /// Adds the sample (t, values) and calls emit(t_row, row) for every row due by t.
  /// `consecutive`: the last sample was taken one step before this one (else no interpolation).
  template <class Emit>
  void add(double t, double dt, const std::vector<double>& values, bool consecutive, Emit&& emit) {
    if (!consecutive) prev_t_ = -1;
    row_.resize(values.size());
    while (next_time() <= std::min(t, end_) + 1e-9 * dt) {
      const double tr = next_time();
      const double w = (prev_t_ >= 0 && t > prev_t_) ? (tr - prev_t_) / (t - prev_t_) : 1.0;
      for (std::size_t g = 0; g < values.size(); ++g)
        row_[g] = w >= 1.0 ? values[g] : (1 - w) * prev_[g] + w * values[g];
      emit(tr, row_);
      ++next_;
    }
    prev_t_ = t;
    prev_ = values;
  }

private:
  double interval_, end_;
  unsigned long next_ = 0;
  double prev_t_ = -1;
  std::vector<double> prev_, row_;
};

/// Streams rows during a run and flushes each one, so an interrupted run stays readable.
class GaugeCsvStream {
public:
  GaugeCsvStream(const std::filesystem::path& file, const std::vector<std::string>& names);
  void write_row(double t, const std::vector<double>& values);

private:
  std::ofstream out_;
};

} // namespace sb
