#include "workbench/output/gauge_record.hpp"

#include "workbench/base/error.hpp"

#include <cerrno>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

namespace sb {

void GaugeRecord::add_row(double t, const std::vector<double>& values) {
  if (stress.size() != names.size()) stress.resize(names.size());
  time.push_back(t);
  for (size_t g = 0; g < names.size(); ++g)
    stress[g].push_back(values.at(g));
}

size_t GaugeRecord::gauge_index(const std::string& name) const {
  for (size_t g = 0; g < names.size(); ++g)
    if (names[g] == name) return g;
  throw std::out_of_range("no gauge named '" + name + "'");
}

std::vector<double> GaugeRecord::column(const std::string& name) const {
  return stress.at(gauge_index(name));
}

static std::string header_line(const std::vector<std::string>& names) {
  std::string h = "time_s";
  for (const auto& n : names)
    h += "," + n;
  return h + "\n";
}

static std::string row_line(double t, const std::vector<double>& v) {
  std::string s = fmt::format("{:.9e}", t);
  for (double x : v)
    s += fmt::format(",{:.9e}", x);
  return s + "\n";
}

void write_gauge_csv(const GaugeRecord& r, const std::filesystem::path& file) {
  std::string text = header_line(r.names);
  std::vector<double> row(r.names.size());
  for (size_t k = 0; k < r.time.size(); ++k) {
    for (size_t g = 0; g < r.names.size(); ++g)
      row[g] = r.stress[g][k];
    text += row_line(r.time[k], row);
  }
  write_file_atomically(file, text);
}

GaugeRecord read_gauge_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot open gauge file", file.string()));
  std::string line;
  if (!std::getline(in, line) || line.rfind("time_s", 0) != 0)
    throw InputError(fmt::format("{}: first line must start with 'time_s'", file.string()));
  GaugeRecord r;
  {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    while (std::getline(ss, cell, ','))
      r.names.push_back(cell);
  }
  r.stress.resize(r.names.size());
  size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(ss, cell, ',')) {
      try {
        values.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw InputError(fmt::format("{}:{}: '{}' is not a number", file.string(), lineno, cell));
      }
    }
    if (values.size() != r.names.size() + 1)
      throw InputError(fmt::format("{}:{}: expected {} columns, found {}", file.string(), lineno,
                                   r.names.size() + 1, values.size()));
    r.time.push_back(values[0]);
    for (size_t g = 0; g < r.names.size(); ++g)
      r.stress[g].push_back(values[g + 1]);
  }
  return r;
}

GaugeCsvStream::GaugeCsvStream(const std::filesystem::path& file,
                               const std::vector<std::string>& names) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  out_.open(file, std::ios::trunc);
  if (!out_)
    throw InputError(fmt::format("{}: cannot open for writing: {}", file.string(),
                                 std::generic_category().message(errno)));
  out_ << header_line(names);
  out_.flush();
}

void GaugeCsvStream::write_row(double t, const std::vector<double>& values) {
  out_ << row_line(t, values);
  out_.flush();
}

} // namespace sb
