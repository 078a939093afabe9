#include "workbench/analysis/compare.hpp"
#include "workbench/base/text.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace sb {
namespace {

const nlohmann::json* figures_of(const nlohmann::json& summary, const std::string& source) {
  if (source == "exact") {
    if (summary.contains("exact") && summary["exact"].contains("figures"))
      return &summary["exact"]["figures"];
    return nullptr;
  }
  if (summary.contains("methods") && summary["methods"].contains(source))
    return &summary["methods"][source];
  return nullptr;
}

std::vector<std::pair<std::string, std::string>> pairs_of(const std::vector<std::string>& src) {
  auto has = [&](const char* s) { return std::find(src.begin(), src.end(), s) != src.end(); };
  std::vector<std::pair<std::string, std::string>> p;
  if (has("lattice") && has("continuum")) p.push_back({"lattice", "continuum"});
  for (const auto& s : src)
    if (s != "exact" && has("exact")) p.push_back({s, "exact"});
  return p;
}

/// a - b, in absolute terms and in % of b; with the 95 % CI half-width `ci` of a (an ensemble
/// mean) also that half-width in % of b.
nlohmann::json diff(double a, double b, std::optional<double> ci) {
  nlohmann::json d;
  d["abs"] = a - b;
  if (b != 0) d["pct"] = 100.0 * (a - b) / std::abs(b);
  if (ci) {
    d["ci95_half_width"] = *ci;
    if (b != 0) d["ci95_pct"] = 100.0 * *ci / std::abs(b);
  }
  return d;
}

/// The 95 % CI half-width of figure `q` of a source that is an ensemble of realizations (its
/// "ensemble" block, ensemble.hpp), at `level` (the gauges or one between_gauges entry).
std::optional<double> ensemble_ci(const nlohmann::json* level, const std::string& q) {
  if (!level || !level->contains(q) || !(*level)[q].is_object()) return std::nullopt;
  return number_at((*level)[q], "ci95_half_width");
}

const nlohmann::json* ensemble_of(const nlohmann::json* figures, const std::string& part) {
  if (!figures || !figures->contains("ensemble") || !(*figures)["ensemble"].contains(part))
    return nullptr;
  return &(*figures)["ensemble"][part];
}

/// The stations a source's figures cover: its gauges, then the impact face where it has one.
std::vector<std::string> stations(const nlohmann::json* figures) {
  std::vector<std::string> names;
  if (!figures) return names;
  if (figures->contains("gauges"))
    for (const auto& [g, unused] : (*figures)["gauges"].items())
      names.push_back(g);
  if (figures->contains("impact_face")) names.push_back("impact_face");
  return names;
}

/// Station g's figures (a gauge's, or the impact face's), or null.
const nlohmann::json* station(const nlohmann::json* figures, const std::string& g) {
  if (!figures) return nullptr;
  if (g == "impact_face")
    return figures->contains("impact_face") ? &(*figures)["impact_face"] : nullptr;
  if (!figures->contains("gauges") || !(*figures)["gauges"].contains(g)) return nullptr;
  return &(*figures)["gauges"][g];
}

/// The ensemble block of station g (ensemble.hpp) of a source that has one.
const nlohmann::json* station_ensemble(const nlohmann::json* figures, const std::string& g) {
  if (!figures || !figures->contains("ensemble")) return nullptr;
  return station(&(*figures)["ensemble"], g);
}

} // namespace

std::optional<double> number_at(const nlohmann::json& j, const std::string& key) {
  if (j.contains(key) && j[key].is_number()) return j[key].get<double>();
  return std::nullopt;
}

std::string display_quantity(const std::string& q, double v, const char* micro) {
  if (q == "wall_time_s") return fmt::format("{:.3f} s", v);
  if (q == "dt_s") return fmt::format("{:.4f} ns", v * 1e9);
  if (ends_with(q, "_s")) return fmt::format("{:.4f} {}s", v * 1e6, micro);
  if (ends_with(q, "_Pa")) return fmt::format("{:.4f} GPa", v * 1e-9);
  if (ends_with(q, "_m_per_s")) return fmt::format("{:.1f} m/s", v);
  return fmt::format("{:.6g}", v);
}

const std::vector<std::string>& compared_gauge_quantities() {
  static const std::vector<std::string> q = {
      "arrival_s", "peak_Pa", "plateau_Pa", "plateau_window_Pa", "rise_time_s", "pulse_duration_s"};
  return q;
}

const std::vector<std::string>& compared_pair_quantities() {
  static const std::vector<std::string> q = {"wave_speed_m_per_s", "Us_m_per_s", "up_m_per_s",
                                             "stress_Pa"};
  return q;
}

std::vector<std::string> sources(const nlohmann::json& summary) {
  std::vector<std::string> s;
  if (figures_of(summary, "exact")) s.push_back("exact");
  if (summary.contains("methods"))
    for (const auto& [name, v] : summary["methods"].items())
      s.push_back(name);
  return s;
}

nlohmann::json differences(const nlohmann::json& summary) {
  const auto src = sources(summary);
  nlohmann::json out;
  out["gauges"] = nlohmann::json::object();
  out["between_gauges"] = nlohmann::json::array();
  for (const auto& [a, b] : pairs_of(src)) {
    const auto* fa = figures_of(summary, a);
    const auto* fb = figures_of(summary, b);
    const std::string label = a + "-" + b;
    for (const auto& g : stations(fa)) {
      const nlohmann::json *ja = station(fa, g), *jb = station(fb, g);
      if (!jb) continue;
      const nlohmann::json* eg = station_ensemble(fa, g);
      for (const auto& q : compared_gauge_quantities()) {
        const auto va = number_at(*ja, q), vb = number_at(*jb, q);
        if (va && vb) out["gauges"][g][q][label] = diff(*va, *vb, ensemble_ci(eg, q));
      }
    }
    const nlohmann::json* ep = ensemble_of(fa, "between_gauges");
    const auto& pa = (*fa)["between_gauges"];
    const auto& pb = (*fb)["between_gauges"];
    for (size_t i = 0; i < pa.size() && i < pb.size(); ++i) {
      nlohmann::json entry;
      entry["from"] = pa[i]["from"];
      entry["to"] = pa[i]["to"];
      entry["pair"] = label;
      for (const auto& q : compared_pair_quantities()) {
        const auto va = number_at(pa[i], q), vb = number_at(pb[i], q);
        const nlohmann::json* ei = ep && i < ep->size() ? &(*ep)[i] : nullptr;
        if (va && vb) entry[q] = diff(*va, *vb, ensemble_ci(ei, q));
      }
      out["between_gauges"].push_back(entry);
    }
  }
  return out;
}

std::string comparison_table(const nlohmann::json& summary) {
  const auto src = sources(summary);
  const auto d = summary.contains("differences") ? summary["differences"] : differences(summary);
  const auto pairs = pairs_of(src);
  std::string s = fmt::format("{:<11} {:<18}", "gauge", "quantity");
  for (const auto& name : src)
    s += fmt::format(" {:>14}", name);
  for (const auto& [a, b] : pairs)
    s += fmt::format(" {:>22}", a + " - " + b);
  s += "\n";
  // Every station any source has, in the first order met (the exact reference first).
  std::vector<std::string> rows;
  for (const auto& name : src)
    for (const auto& g : stations(figures_of(summary, name)))
      if (std::find(rows.begin(), rows.end(), g) == rows.end()) rows.push_back(g);
  for (const auto& g : rows) {
    for (const auto& q : compared_gauge_quantities()) {
      std::string row = fmt::format("{:<11} {:<18}", g, q);
      bool any = false;
      for (const auto& name : src) {
        const nlohmann::json* at = station(figures_of(summary, name), g);
        const auto v = at ? number_at(*at, q) : std::nullopt;
        row += fmt::format(" {:>14}", v ? display_quantity(q, *v) : "-");
        any = any || v.has_value();
      }
      for (const auto& [a, b] : pairs) {
        const std::string label = a + "-" + b;
        if (d["gauges"].contains(g) && d["gauges"][g].contains(q) &&
            d["gauges"][g][q].contains(label)) {
          const auto& x = d["gauges"][g][q][label];
          row += fmt::format(" {:>13} ({:>+6.2f}%)", display_quantity(q, x["abs"].get<double>()),
                             x.value("pct", 0.0));
          if (x.contains("ci95_pct")) row += fmt::format(" +-{:.2f}%", x["ci95_pct"].get<double>());
        } else {
          row += fmt::format(" {:>22}", "-");
        }
      }
      if (any) s += row + "\n";
    }
  }
  return s;
}

} // namespace sb
