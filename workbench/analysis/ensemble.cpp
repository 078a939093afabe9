#include "workbench/analysis/ensemble.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace sb {

double student_t975(int dof) {
  static constexpr double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                        2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                        2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                        2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1)
    throw InputError(fmt::format("student_t975: {} degrees of freedom, expected >= 1", dof));
  if (dof <= 30) return kTable[dof - 1];
  // Cornish-Fisher series of t in the normal quantile z (Abramowitz & Stegun 26.7.5).
  const double z = 1.959963985, v = dof;
  return z + (z * z * z + z) / (4 * v) +
         (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

EnsembleStat ensemble_stat(const std::vector<double>& values) {
  if (values.empty()) throw InputError("ensemble: no values");
  EnsembleStat s;
  s.values = values;
  const double n = static_cast<double>(values.size());
  for (double v : values)
    s.mean += v / n;
  if (values.size() > 1) {
    double ss = 0;
    for (double v : values)
      ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (n - 1));
    s.ci95 = student_t975(static_cast<int>(values.size()) - 1) * s.sd / std::sqrt(n);
  }
  return s;
}

nlohmann::json ensemble_json(const EnsembleStat& s) {
  return {{"mean", s.mean},
          {"sd", s.sd},
          {"ci95_half_width", s.ci95},
          {"n", s.values.size()},
          {"values", s.values}};
}

nlohmann::json ensemble_wave(const std::vector<nlohmann::json>& waves) {
  if (waves.empty()) throw InputError("ensemble: no waves");
  std::vector<std::string> kinds;
  for (const auto& w : waves)
    kinds.push_back(w.value("kind", std::string("unknown")));
  const std::string first = waves.front().value("why", std::string());
  for (const auto& k : kinds) {
    const long n = std::count(kinds.begin(), kinds.end(), k);
    if (2 * n > static_cast<long>(kinds.size()))
      return {{"kind", k},
              {"why", fmt::format("{} of {} runs {} ({}); first run: {}", n, kinds.size(), k,
                                  fmt::join(kinds, ", "), first)}};
  }
  return {{"kind", "mixed"},
          {"why", fmt::format("no kind in more than half of {} runs ({}); first run: {}",
                              kinds.size(), fmt::join(kinds, ", "), first)}};
}

nlohmann::json ensemble_between_gauges(const std::vector<nlohmann::json>& pairs) {
  nlohmann::json e = ensemble_figures(pairs);
  for (std::size_t i = 0; i < e.size(); ++i) {
    std::vector<nlohmann::json> waves;
    for (const auto& p : pairs)
      if (i < p.size() && p[i].contains("wave")) waves.push_back(p[i]["wave"]);
    if (waves.size() == pairs.size() && e[i].contains("wave"))
      e[i]["wave"].update(ensemble_wave(waves));
  }
  return e;
}

nlohmann::json ensemble_figures(const std::vector<nlohmann::json>& sets) {
  if (sets.empty()) throw InputError("ensemble: no figure sets");
  const nlohmann::json& first = sets.front();
  if (first.is_number()) {
    std::vector<double> v;
    for (const auto& s : sets)
      if (s.is_number()) v.push_back(s.get<double>());
    return v.size() == sets.size() ? ensemble_json(ensemble_stat(v)) : nlohmann::json();
  }
  if (first.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < first.size(); ++i) {
      std::vector<nlohmann::json> items;
      for (const auto& s : sets)
        if (s.is_array() && i < s.size()) items.push_back(s[i]);
      if (items.size() == sets.size()) out.push_back(ensemble_figures(items));
    }
    return out;
  }
  if (!first.is_object()) return first;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : first.items()) {
    std::vector<nlohmann::json> items;
    for (const auto& s : sets)
      if (s.is_object() && s.contains(key)) items.push_back(s[key]);
    nlohmann::json e = items.size() == sets.size() ? ensemble_figures(items) : nlohmann::json();
    if (e.is_null())
      out["missing"].push_back(key);
    else
      out[key] = e;
  }
  return out;
}

nlohmann::json ensemble_means(const nlohmann::json& e) {
  if (e.is_object() && e.contains("ci95_half_width") && e.contains("mean")) return e["mean"];
  if (e.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : e)
      out.push_back(ensemble_means(x));
    return out;
  }
  if (!e.is_object()) return e;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : e.items())
    if (key != "missing") out[key] = ensemble_means(value);
  return out;
}

namespace {
/// Value of the piecewise-linear signal (t, s) at time x, with t increasing and x within it.
double interpolate(const std::vector<double>& t, const std::vector<double>& s, double x) {
  const auto it = std::lower_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return s.front();
  if (it == t.end()) return s.back();
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  const double w = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - w) * s[k - 1] + w * s[k];
}
} // namespace

RecordEnvelope record_envelope(const std::vector<GaugeRecord>& records, double interval) {
  if (records.empty()) throw InputError("ensemble: no gauge records");
  if (!(interval > 0)) throw InputError("ensemble: the grid interval must be positive");
  double t0 = -1e300, t1 = 1e300;
  for (const auto& r : records) {
    if (r.names != records.front().names)
      throw InputError("ensemble: the realizations' gauge records have different gauges");
    if (r.time.size() < 2) throw InputError("ensemble: a gauge record has fewer than 2 rows");
    t0 = std::max(t0, r.time.front());
    t1 = std::min(t1, r.time.back());
  }
  if (!(t1 > t0)) throw InputError("ensemble: the realizations' gauge records do not overlap");
  RecordEnvelope e;
  const std::size_t n_gauges = records.front().names.size();
  for (GaugeRecord* r : {&e.mean, &e.low, &e.high}) {
    r->names = records.front().names;
    r->stress.assign(n_gauges, {});
  }
  const std::size_t rows =
      static_cast<std::size_t>(std::floor((t1 - t0) / interval * (1 + 1e-12))) + 1;
  for (std::size_t k = 0; k < rows; ++k) {
    const double t = std::min(t1, t0 + static_cast<double>(k) * interval);
    for (GaugeRecord* r : {&e.mean, &e.low, &e.high})
      r->time.push_back(t);
    for (std::size_t g = 0; g < n_gauges; ++g) {
      double sum = 0, lo = 1e300, hi = -1e300;
      for (const auto& r : records) {
        const double v = interpolate(r.time, r.stress[g], t);
        sum += v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      e.mean.stress[g].push_back(sum / static_cast<double>(records.size()));
      e.low.stress[g].push_back(lo);
      e.high.stress[g].push_back(hi);
    }
  }
  return e;
}

} // namespace sb
