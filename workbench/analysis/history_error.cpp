#include "workbench/analysis/history_error.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>

namespace sb {
namespace {

// Linear interpolation of (time, value) at t, clamped at the ends.
double interpolate(const std::vector<double>& time, const std::vector<double>& value, double t) {
  if (time.empty()) throw InputError("interpolate: empty signal");
  if (t <= time.front()) return value.front();
  if (t >= time.back()) return value.back();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const size_t k = static_cast<size_t>(it - time.begin());
  const double w = (t - time[k - 1]) / (time[k] - time[k - 1]);
  return (1 - w) * value[k - 1] + w * value[k];
}

} // namespace

double relative_l2_error(const std::vector<double>& time, const std::vector<double>& signal,
                         const std::vector<double>& ref_time, const std::vector<double>& ref) {
  if (time.size() < 2 || time.size() != signal.size() || ref_time.size() != ref.size())
    throw InputError("relative_l2_error: signals need matching time and value arrays");
  double num = 0, den = 0;
  size_t used = 0;
  for (size_t k = 0; k < ref_time.size(); ++k) {
    if (ref_time[k] < time.front() || ref_time[k] > time.back()) continue;
    const double d = interpolate(time, signal, ref_time[k]) - ref[k];
    num += d * d;
    den += ref[k] * ref[k];
    ++used;
  }
  if (used == 0) throw InputError("relative_l2_error: the signal and the reference do not overlap");
  if (den == 0) throw InputError("relative_l2_error: the reference is zero");
  return std::sqrt(num / den);
}

std::map<std::string, double> history_errors(const GaugeRecord& exact, const GaugeRecord& record) {
  std::map<std::string, double> out;
  for (std::size_t g = 0; g < exact.names.size(); ++g) {
    const auto m = std::find(record.names.begin(), record.names.end(), exact.names[g]);
    if (m == record.names.end()) continue;
    try {
      const auto& signal = record.stress[static_cast<std::size_t>(m - record.names.begin())];
      out[exact.names[g]] = relative_l2_error(record.time, signal, exact.time, exact.stress[g]);
    } catch (const InputError&) {
      // no overlap or a zero reference: no figure
    }
  }
  return out;
}

} // namespace sb
