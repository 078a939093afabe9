// Time series of every gauge of one run: the output contract shared by all methods.
// gauges.csv: column `time_s`, then one column per gauge by name; stress in Pa, compressive
// positive.
#pragma once

#include "workbench/atomic_file.hpp"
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

/// Streams rows during a run and flushes each one, so an interrupted run stays readable.
class GaugeCsvStream {
public:
  GaugeCsvStream(const std::filesystem::path& file, const std::vector<std::string>& names);
  void write_row(double t, const std::vector<double>& values);

private:
  std::ofstream out_;
};

} // namespace sb
