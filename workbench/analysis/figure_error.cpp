#include "workbench/analysis/figure_error.hpp"

#include <cmath>

namespace sb {
namespace {

void add_error(nlohmann::json& out, const char* name, const nlohmann::json& exact,
               const nlohmann::json& run, const char* key) {
  if (!exact.contains(key) || !run.contains(key)) return;
  if (!exact[key].is_number() || !run[key].is_number()) return;
  const double e = exact[key].get<double>(), r = run[key].get<double>();
  if (e == 0 || !std::isfinite(e) || !std::isfinite(r)) return;
  out[name] = (r - e) / e;
}

} // namespace

nlohmann::json figure_errors(const nlohmann::json& exact_figures, const nlohmann::json& figures) {
  nlohmann::json out = nlohmann::json::object();
  if (exact_figures.contains("gauges") && figures.contains("gauges"))
    for (const auto& [g, ef] : exact_figures["gauges"].items()) {
      if (!figures["gauges"].contains(g)) continue;
      nlohmann::json e = nlohmann::json::object();
      add_error(e, "plateau", ef, figures["gauges"][g], "plateau_window_Pa");
      add_error(e, "arrival", ef, figures["gauges"][g], "arrival_s");
      if (!e.empty()) out[g] = e;
    }
  const auto pair = [](const nlohmann::json& f) {
    return f.contains("between_gauges") && f["between_gauges"].is_array() &&
                   !f["between_gauges"].empty()
               ? f["between_gauges"][0]
               : nlohmann::json::object();
  };
  nlohmann::json w = nlohmann::json::object();
  add_error(w, "wave_speed", pair(exact_figures), pair(figures), "wave_speed_m_per_s");
  if (!w.empty()) out["between_gauges"] = w;
  return out;
}

} // namespace sb
